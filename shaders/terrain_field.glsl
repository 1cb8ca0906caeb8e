// The heightfield as the terrain programs' stages see it (TerrainFieldUniforms sets these).
uniform sampler2D uHeights; // R32F world heights, row 0 first, GL_LINEAR, clamp to edge
uniform vec2 uFieldMax;     // (width - 1, height - 1)
uniform vec2 uOrigin;       // world (x, z) of sample (0, 0)
uniform vec2 uSpacing;      // world distance between samples along x and z
