// Level of detail without GL: the quadtree, a selection for a camera, the vertex morph, culling.

#include "ExampleCheck.hpp"

#include <terrain/Camera.hpp>
#include <terrain/Frustum.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/LodMorph.hpp>
#include <terrain/LodPatch.hpp>
#include <terrain/LodQuadtree.hpp>
#include <terrain/LodQuadtreeDesc.hpp>
#include <terrain/LodScreen.hpp>
#include <terrain/LodSelection.hpp>
#include <terrain/LodSettings.hpp>

#include <cstdio>

int main() {
    // [lod-select]
    const terrain::Heightfield field = terrain::generateIsland({.width = 513});
    const terrain::LodQuadtree tree(field, {.patchSize = 32}); // 5 levels for 513^2
    const terrain::Camera camera; // the default pose, (-3, 3, -3) looking at the island
    const glm::mat4 viewProjection = camera.projectionMatrix(4.0f / 3.0f) * camera.viewMatrix();

    terrain::LodSelection selection; // keep it between frames: no allocation once grown
    tree.select(viewProjection, camera.position(), {.morphFraction = 0.3f}, selection);
    std::size_t triangles = 0;
    for (const terrain::LodPatch& patch : selection.patches) {
        // Draw a patch.quads x patch.quads grid at sample patch.origin, one vertex every
        // patch.step samples, morphing over [patch.morphStart, patch.morphEnd].
        triangles += 2 * std::size_t(patch.quads) * std::size_t(patch.quads);
    }
    // [lod-select]
    example::check(tree.levels() == 5, "513^2 with 32-quad patches has 5 levels");
    example::check(!selection.patches.empty() && triangles == selection.triangleCount(),
                   "the island in view selects patches of 2 * quads^2 triangles each");
    example::check(selection.levelRange.size() == std::size_t(tree.levels()),
                   "one range per level");
    std::printf("%zu patches, %zu culled, %zu triangles\n", selection.patches.size(),
                selection.culled.size(), selection.triangleCount());

    // [lod-screen]
    // Screen-space ranges: given how the view maps lengths to pixels, level 0 reaches as far as
    // full-resolution vertices stay settings.vertexSpacingPixels (6) apart on a 600-pixel target.
    const terrain::LodScreen screen =
        terrain::LodScreen::fromProjection(camera.projectionMatrix(4.0f / 3.0f), 600);
    terrain::LodSelection onScreen;
    tree.select(viewProjection, camera.position(), {}, onScreen, screen);
    // A target twice as tall is refined twice as far.
    terrain::LodSelection onLargeScreen;
    tree.select(viewProjection, camera.position(), {}, onLargeScreen,
                terrain::LodScreen::fromProjection(camera.projectionMatrix(4.0f / 3.0f), 1200));
    // [lod-screen]
    example::check(screen.pixelsPerUnit > 0.0f && !screen.orthographic,
                   "a perspective projection gives pixels per unit at distance 1");
    example::check(onLargeScreen.levelRange[0] > onScreen.levelRange[0] &&
                       onLargeScreen.triangleCount() >= onScreen.triangleCount(),
                   "a taller target refines farther");

    // [lod-morph]
    // What the terrain vertex shader computes, on the CPU: vertex (a, b) of a patch.
    const terrain::LodPatch& patch = selection.patches.front();
    const terrain::MorphedVertex v =
        terrain::morphedVertex(field, tree, patch, {1, 0}, camera.position());
    // v.position is in world units, v.uv over the whole field, v.morph in [0, 1]:
    // terrain::morphFactor(distance, patch.morphStart, patch.morphEnd).
    // [lod-morph]
    example::check(v.morph >= 0.0f && v.morph <= 1.0f, "the morph factor is in [0, 1]");
    example::check(v.uv.x >= 0.0f && v.uv.x <= 1.0f, "uv lies on the field");

    // [frustum]
    const terrain::Frustum frustum(viewProjection);
    const bool islandVisible = frustum.intersects(field.worldMin(), field.worldMax());
    // A box behind the camera (which looks toward +x, +z):
    const terrain::Frustum::Containment behind =
        frustum.classify({-20.0f, 0.0f, -20.0f}, {-19.0f, 1.0f, -19.0f});
    // [frustum]
    example::check(islandVisible, "the island is in view");
    example::check(behind == terrain::Frustum::Containment::Outside, "a box behind is Outside");
    example::check(frustum.contains(camera.position() + camera.front() * 1.0f),
                   "a point 1 unit ahead is inside");
    return 0;
}
