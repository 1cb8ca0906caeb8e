#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/TerrainMesh.hpp>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

namespace terrain {
namespace {

Heightfield fieldOf(int w, int h, float scale, const std::function<float(float, float)>& f) {
    std::vector<float> samples(std::size_t(w) * std::size_t(h));
    for (int i = 0; i < h; ++i) {
        for (int j = 0; j < w; ++j) {
            samples[std::size_t(i) * std::size_t(w) + std::size_t(j)] =
                f(float(j) * scale, float(i) * scale);
        }
    }
    return Heightfield::fromSamples(w, h, samples, {.horizontalScale = scale});
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float tol, const char* what, int i, int j) {
    EXPECT_NEAR(a.x, b.x, tol) << what << " at " << i << "," << j;
    EXPECT_NEAR(a.y, b.y, tol) << what << " at " << i << "," << j;
    EXPECT_NEAR(a.z, b.z, tol) << what << " at " << i << "," << j;
}

TEST(TerrainMeshTest, CountsAndMappingOfANonSquareField) {
    const Heightfield field = fieldOf(7, 5, 0.3f, [](float x, float z) { return x * z - 1.0f; });
    const TerrainMesh mesh(field);
    EXPECT_EQ(mesh.rows(), 5);
    EXPECT_EQ(mesh.columns(), 7);
    ASSERT_EQ(mesh.vertexCount(), 35u);
    ASSERT_EQ(mesh.indexCount(), 4u * 6u * 6u);
    EXPECT_EQ(mesh.triangleCount(), 48u);
    EXPECT_EQ(mesh.sizeInBytes(), 35u * 32u + 144u * 4u);
    for (int i = 0; i < 5; ++i) {
        for (int j = 0; j < 7; ++j) {
            const TerrainVertex& v = mesh.vertices()[std::size_t(i * 7 + j)];
            // The reference mapping: (j * s, height, i * s), uv (j / (w-1), i / (h-1)).
            EXPECT_EQ(v.position, glm::vec3(float(j) * 0.3f, field.sample(i, j), float(i) * 0.3f));
            EXPECT_EQ(v.position, field.position(i, j));
            EXPECT_EQ(v.uv, glm::vec2(float(j) / 6.0f, float(i) / 4.0f));
            EXPECT_EQ(v.normal, field.normal(i, j));
        }
    }
    // Quad (r, c) -> triangles (a, c, b), (b, c, d).
    const auto idx = mesh.indices();
    const std::size_t q = (2 * 6 + 3) * 6; // quad row 2, column 3
    const std::uint32_t a = 2 * 7 + 3;
    EXPECT_EQ(idx[q + 0], a);
    EXPECT_EQ(idx[q + 1], a + 7);
    EXPECT_EQ(idx[q + 2], a + 1);
    EXPECT_EQ(idx[q + 3], a + 1);
    EXPECT_EQ(idx[q + 4], a + 7);
    EXPECT_EQ(idx[q + 5], a + 8);
    for (std::uint32_t k : idx) {
        EXPECT_LT(k, mesh.vertexCount());
    }
}

TEST(TerrainMeshTest, NormalsOfAnalyticSurfaces) {
    const float s = 0.1f;
    // Flat plane.
    {
        const TerrainMesh mesh(fieldOf(9, 6, s, [](float, float) { return 0.7f; }));
        for (const TerrainVertex& v : mesh.vertices()) {
            EXPECT_EQ(v.normal, glm::vec3(0.0f, 1.0f, 0.0f));
        }
    }
    // Tilted plane: exact everywhere, one-sided border differences included.
    {
        const TerrainMesh mesh(
            fieldOf(9, 6, s, [](float x, float z) { return 0.4f * x - 1.3f * z + 2.0f; }));
        const glm::vec3 expected = glm::normalize(glm::vec3(-0.4f, 1.0f, 1.3f));
        for (int i = 0; i < 6; ++i) {
            for (int j = 0; j < 9; ++j) {
                expectNear(mesh.vertices()[std::size_t(i * 9 + j)].normal, expected, 2e-5f,
                           "tilted", i, j);
            }
        }
    }
    // Paraboloid y = a((x-cx)^2 + (z-cz)^2): central differences of a quadratic are exact inside;
    // the one-sided border differences are off by a * s in the slope.
    {
        const int w = 21;
        const int h = 17;
        const float a = 0.8f;
        const float cx = 1.0f;
        const float cz = 0.8f;
        const TerrainMesh mesh(fieldOf(w, h, s, [&](float x, float z) {
            return a * ((x - cx) * (x - cx) + (z - cz) * (z - cz));
        }));
        for (int i = 0; i < h; ++i) {
            for (int j = 0; j < w; ++j) {
                const glm::vec3 p = mesh.vertices()[std::size_t(i * w + j)].position;
                const glm::vec3 expected =
                    glm::normalize(glm::vec3(-2.0f * a * (p.x - cx), 1.0f, -2.0f * a * (p.z - cz)));
                const bool border = i == 0 || j == 0 || i == h - 1 || j == w - 1;
                expectNear(mesh.vertices()[std::size_t(i * w + j)].normal, expected,
                           border ? a * s : 1e-4f, "paraboloid", i, j);
            }
        }
    }
}

TEST(TerrainMeshTest, WindingIsCounterClockwiseFromAbove) {
    const Heightfield field = generateIsland({.seed = 3, .width = 65, .height = 40});
    const TerrainMesh mesh(field);
    const auto v = mesh.vertices();
    const auto idx = mesh.indices();
    for (std::size_t t = 0; t < idx.size(); t += 3) {
        const glm::vec3 p0 = v[idx[t]].position;
        const glm::vec3 p1 = v[idx[t + 1]].position;
        const glm::vec3 p2 = v[idx[t + 2]].position;
        // Counter-clockwise seen from +Y <=> the right-handed face normal points up.
        ASSERT_GT(glm::cross(p1 - p0, p2 - p0).y, 0.0f) << "triangle " << t / 3;
    }
}

TEST(TerrainMeshTest, RegionMatchesTheWholeMeshAndThreadsDoNotChangeIt) {
    const Heightfield field = generateIsland({.seed = 11, .width = 301, .height = 157});
    const TerrainMesh whole(field, {.threads = 1});
    const TerrainMesh parallel(field, {.threads = 3});
    ASSERT_EQ(whole.vertexCount(), parallel.vertexCount());
    EXPECT_EQ(std::memcmp(whole.vertices().data(), parallel.vertices().data(),
                          whole.vertexCount() * sizeof(TerrainVertex)),
              0);
    EXPECT_EQ(std::memcmp(whole.indices().data(), parallel.indices().data(),
                          whole.indexCount() * sizeof(std::uint32_t)),
              0);

    // A region's vertices (normals included: they use neighbours outside the region) are the
    // whole mesh's; its indices are region-local.
    TerrainMesh region(field, {.firstRow = 40, .firstColumn = 0, .rows = 33, .columns = 17});
    auto check = [&](const TerrainMesh& m) {
        for (int r = 0; r < m.rows(); ++r) {
            for (int c = 0; c < m.columns(); ++c) {
                const TerrainVertex& a = m.vertices()[std::size_t(r * m.columns() + c)];
                const TerrainVertex& b =
                    whole.vertices()[std::size_t((m.firstRow() + r) * 301 + m.firstColumn() + c)];
                ASSERT_EQ(a.position, b.position);
                ASSERT_EQ(a.normal, b.normal);
                ASSERT_EQ(a.uv, b.uv);
            }
        }
        EXPECT_EQ(m.indexCount(), std::size_t(m.rows() - 1) * std::size_t(m.columns() - 1) * 6);
    };
    check(region);
    // Rebuild in place into a smaller, then a larger region at the far corner.
    region.rebuild(field, {.firstRow = 150, .firstColumn = 290, .rows = 7, .columns = 11});
    check(region);
    region.rebuild(field, {.firstRow = 100, .firstColumn = 200});
    EXPECT_EQ(region.rows(), 57);
    EXPECT_EQ(region.columns(), 101);
    check(region);
}

TEST(TerrainMeshTest, InvalidRegionsAreErrors) {
    const Heightfield field = fieldOf(10, 8, 1.0f, [](float, float) { return 0.0f; });
    auto expectError = [&](const TerrainMeshDesc& desc, const char* fragment) {
        try {
            TerrainMesh mesh(field, desc);
            ADD_FAILURE() << "no error for " << fragment;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        }
    };
    expectError({.rows = 1}, "TerrainMeshDesc.rows");
    expectError({.firstColumn = -1}, "TerrainMeshDesc.firstColumn");
    expectError({.firstRow = 7}, "10x8");
    expectError({.firstColumn = 5, .columns = 6}, "inside");
    expectError({.threads = -2}, "TerrainMeshDesc.threads");
    EXPECT_THROW(TerrainMesh{Heightfield{}}, Error);
    EXPECT_NO_THROW(TerrainMesh(field, {.firstRow = 6, .firstColumn = 8}));
}

} // namespace
} // namespace terrain
