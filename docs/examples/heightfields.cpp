// Heightfields: units and scales, the procedural island, queries and meshes.

#include "ExampleCheck.hpp"

#include <terrain/Heightfield.hpp>
#include <terrain/HeightfieldDesc.hpp>
#include <terrain/Image.hpp>
#include <terrain/IslandDesc.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/TerrainMesh.hpp>
#include <terrain/TerrainMeshDesc.hpp>
#include <terrain/TerrainVertex.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

namespace {

bool near(float a, float b) {
    return std::abs(a - b) < 1e-5f;
}

void unitsAndScales() {
    // [heightfield-units]
    // An 8-bit height image: 0 is the lowest step, 255 the highest.
    terrain::Image image(3, 2, 1, terrain::PixelType::U8);
    image.u8()[5] = 255; // row 1, column 2

    // Defaults for 8-bit sources: 5/255 units per step, offset -2.4, 0.05 units between samples.
    const terrain::Heightfield reference = terrain::Heightfield::fromImage(image);
    // reference.sample(0, 0) == -2.4, reference.sample(1, 2) == 2.6, worldWidth() == 0.1

    // Your own units: 30 m between samples, 0.5 m per step, sea floor at -20 m.
    const terrain::Heightfield metres = terrain::Heightfield::fromImage(
        image, {.horizontalScale = 30.0f, .verticalScale = 0.5f, .offset = -20.0f});
    // metres.sample(1, 2) == 255 * 0.5 - 20 == 107.5

    // Or stretch whatever range the source has onto [low, high].
    const terrain::Heightfield normalised = terrain::Heightfield::fromImage(
        image, {.normalize = true, .normalizedLow = 0.0f, .normalizedHigh = 1.0f});
    // [heightfield-units]
    example::check(near(reference.sample(0, 0), -2.4f) && near(reference.sample(1, 2), 2.6f),
                   "8-bit steps span -2.4..2.6 by default");
    example::check(near(reference.worldWidth(), 0.1f), "default horizontal scale 0.05");
    example::check(near(metres.sample(1, 2), 107.5f) && near(metres.worldDepth(), 30.0f),
                   "explicit scales apply as sample * verticalScale + offset");
    example::check(near(normalised.minHeight(), 0.0f) && near(normalised.maxHeight(), 1.0f),
                   "normalize maps min..max onto normalizedLow..normalizedHigh");
}

void islandAndQueries() {
    // [heightfield]
    // The procedural island: 12.8 units wide at any resolution, heights -2.4..2.6.
    const terrain::Heightfield island = terrain::generateIsland({.seed = 7, .width = 129});
    const float h = island.heightAt(6.4f, 6.4f);      // bilinear, at world (x, z)
    const glm::vec3 up = island.normalAt(6.4f, 6.4f); // unit normal there
    const glm::vec3 corner = island.worldMax();       // (worldWidth, maxHeight, worldDepth)
    const glm::vec3 p = island.position(0, 128);      // sample row 0, column 128

    // Float samples from memory keep their values (verticalScale 1, offset 0).
    const terrain::Heightfield small =
        terrain::Heightfield::fromSamples(2, 2, std::vector<float>{0.0f, 1.0f, 2.0f, 3.0f});
    // [heightfield]
    example::check(h >= island.minHeight() && h <= island.maxHeight(), "heightAt is in range");
    example::check(near(glm::length(up), 1.0f), "normalAt is a unit vector");
    example::check(near(corner.x, 12.8f) && near(p.x, 12.8f) && near(p.z, 0.0f),
                   "the island spans 12.8 units; column j is x = j * scale");
    example::check(small.sample(1, 1) == 3.0f && near(small.heightAt(0.025f, 0.025f), 1.5f),
                   "memory samples are heights as given, bilinear in between");
}

void meshes() {
    const terrain::Heightfield island = terrain::generateIsland({.width = 129});
    // [terrain-mesh]
    // A region of 33 rows x 65 columns starting at column 64; normals use the samples around it.
    terrain::TerrainMesh mesh(island, {.firstColumn = 64, .rows = 33, .columns = 65});
    const terrain::TerrainVertex first = mesh.vertices()[0]; // position, normal, uv: 32 bytes
    const std::size_t triangles = mesh.triangleCount();      // 2 per quad: 2 * 32 * 64

    mesh.rebuild(island, {.rows = 17}); // another region, reusing the storage
    // [terrain-mesh]
    example::check(triangles == 2 * 32 * 64, "two triangles per quad");
    example::check(near(first.position.x, island.position(0, 64).x) &&
                       near(first.position.y, island.sample(0, 64)),
                   "vertex (0, 0) is sample (firstRow, firstColumn)");
    example::check(mesh.rows() == 17 && mesh.columns() == 129 && mesh.indexCount() == 16 * 128 * 6,
                   "rebuild covers the new region");
}

} // namespace

int main() {
    unitsAndScales();
    islandAndQueries();
    meshes();
    std::printf("heightfields: ok\n");
    return 0;
}
