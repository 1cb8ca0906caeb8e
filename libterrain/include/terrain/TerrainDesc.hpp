#pragma once

#include <terrain/Fitted.hpp>
#include <terrain/HeightfieldDesc.hpp>
#include <terrain/IslandDesc.hpp>
#include <terrain/LodQuadtreeDesc.hpp>
#include <terrain/LodSettings.hpp>
#include <terrain/TerrainStreamingDesc.hpp>

#include <glm/vec3.hpp>

#include <filesystem>

namespace terrain {

// How the terrain looks when drawn for debugging.
enum class TerrainDebugView { None, Wireframe, LodLevels };

// The terrain: a heightfield (from an image, or the procedural island when none is given), its
// level of detail, texturing and lighting. Defaults are the reference engine's.
struct TerrainDesc {
    std::filesystem::path heightmap{}; // any image Image reads; empty: the procedural island
    HeightfieldDesc heightfield{};     // units and scales (reference: 0.05, 5/255, -2.4 for 8-bit)
    IslandDesc island{};               // the procedural island, when heightmap is empty
    // Colour texture stretched once over the field; empty: height/slope colouring (sand, grass,
    // rock, snow).
    std::filesystem::path colourTexture{};
    // Detail texture tiled detailLevel times, combined as colour + detail - 0.5 (the reference);
    // empty with a colour texture: a procedural detail noise.
    std::filesystem::path detailTexture{};
    float detailLevel = 50.0f;
    float ambient = 0.2f;  // Phong ambient strength (reference 0.2)
    float diffuse = 0.8f;  // Phong diffuse strength (reference 0.8)
    float specular = 0.0f; // Phong specular strength (the reference has none)
    float shininess = 16.0f;
    // Procedural colouring bands, world heights: sand up to coastHeight, snow from snowHeight
    // (island -0.8 and 1.9; fitted to the terrain's height range above the water, Fitted.hpp).
    Fitted<float> coastHeight = Fitted<float>::follow(-0.8f);
    Fitted<float> snowHeight = Fitted<float>::follow(1.9f);
    // Without a colour texture: sand, grass, rock and snow as layers blended by height, slope and
    // world-space noise, with height-based transitions and per-layer colour variation (the
    // default); false: the reference look's smooth height/slope bands.
    bool layeredMaterial = true;
    // Normals from the heights at sample resolution in the fragment shader, so coarse LOD levels
    // shade as finely as the finest; false: per vertex, interpolated. A streamed terrain has
    // them per vertex whatever this says.
    bool fragmentNormals = true;
    // With fragmentNormals: the fragments read each sample's height differences from a texture
    // of their own, one tap instead of four of the heights for the same normals (about 4% of a
    // frame on a software rasteriser), at the price of as much GPU memory again as the height
    // texture (4 bytes a sample) and of making and uploading it at start (about 0.2 s for 4097^2
    // samples there); false: four taps.
    bool fragmentNormalTexture = true;
    // For the layered material, a splat map stretched once over the terrain (as colourTexture):
    // its red, green, blue and alpha are the weights of sand, grass, rock and snow (an RGB map
    // has no snow), replacing the height, slope and noise rules; the height-based transitions
    // and each layer's colour variation stay. Empty: the rules.
    std::filesystem::path splatMap{};
    // For the layered material, a detail map per layer, tiled every layerMapScale world units:
    // its normal bends the lighting, its shade varies the layer's colour and its height decides
    // where two layers meet. Read for the two strongest layers at each point, with the strongest
    // also projected from the side on steep ground (triplanar) so cliffs do not stretch. False:
    // the layers' colours and noise alone.
    bool layerMaps = true;
    // World size of one tile of the layer maps (island 0.4; fitted to the terrain's extent).
    Fitted<float> layerMapScale = Fitted<float>::follow(0.4f);
    // A folder with the user's own maps, layer-sand.png, layer-grass.png, layer-rock.png and
    // layer-snow.png (terrain-make-assets writes the library's as a start): RGBA, red and green
    // the tangent-space normal's x and y as 0.5 + 0.5 n, blue the shade (0.5 unchanged), alpha
    // the height. Empty: the library's procedural maps.
    std::filesystem::path layerMapFolder{};
    LodQuadtreeDesc lodTree{};
    LodSettings lod{};
    // Heights read from disk a tile at a time under memory budgets, for rasters bigger than
    // memory; off: the whole heightfield is loaded and uploaded once.
    TerrainStreamingDesc streaming{};

    // Throws Error naming the field ("terrain.detailLevel must be > 0, got 0").
    void validate() const;
};

} // namespace terrain
