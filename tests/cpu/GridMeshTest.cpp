// The grid the terrain's patches and the water share: exact corners, row-major points, every
// triangle counter-clockwise seen from +Y.
#include "core/GridMesh.hpp"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <gtest/gtest.h>

namespace terrain::detail {
namespace {

TEST(GridMesh, PointsSpanTheGridExactly) {
    const std::vector<float> patch = gridPoints(32, 0.0f, 32.0f);
    ASSERT_EQ(patch.size(), 33u * 33u * 2u);
    for (int j = 0; j <= 32; ++j) {
        for (int i = 0; i <= 32; ++i) {
            ASSERT_EQ(patch[std::size_t(j * 33 + i) * 2], float(i));
            ASSERT_EQ(patch[std::size_t(j * 33 + i) * 2 + 1], float(j));
        }
    }
    const std::vector<float> water = gridPoints(3, -1.0f, 2.0f);
    EXPECT_EQ(water.front(), -1.0f);
    EXPECT_EQ(water.back(), 1.0f);
}

TEST(GridMesh, TrianglesCoverEveryQuadFacingUp) {
    const int quads = 5;
    const std::vector<float> p = gridPoints(quads, 0.0f, 1.0f);
    const std::vector<std::uint32_t> index = gridTriangles<std::uint32_t>(quads);
    ASSERT_EQ(index.size(), std::size_t(quads * quads * 6));
    EXPECT_EQ(gridTriangles<std::uint16_t>(quads).size(), index.size());
    float area = 0.0f;
    for (std::size_t t = 0; t < index.size(); t += 3) {
        auto at = [&](std::uint32_t v) { return glm::vec3(p[v * 2], 0.0f, p[v * 2 + 1]); };
        const glm::vec3 a = at(index[t]);
        const glm::vec3 normal = glm::cross(at(index[t + 1]) - a, at(index[t + 2]) - a);
        EXPECT_GT(normal.y, 0.0f) << "triangle " << t / 3 << " faces down";
        area += 0.5f * normal.y;
    }
    EXPECT_NEAR(area, 1.0f, 1e-5f); // the unit square, covered once
}

// The skirt: one copy of every border point, walls over every border step, each facing out of the
// grid, and together as tall as they are long all round (the grid's perimeter, at unit height).
TEST(GridMesh, SkirtWallsHangFromEveryBorderStepFacingOutward) {
    const int quads = 4;
    const std::vector<float> p = gridPoints(quads, 0.0f, 1.0f);
    const std::vector<int> border = gridBorder(quads);
    ASSERT_EQ(border.size(), std::size_t(4 * quads));
    const auto first = std::uint32_t(p.size() / 2);
    const std::vector<std::uint32_t> index = skirtTriangles<std::uint32_t>(quads, first);
    ASSERT_EQ(index.size(), border.size() * 6);
    EXPECT_EQ(skirtTriangles<std::uint16_t>(quads, std::uint16_t(first)).size(), index.size());
    auto at = [&](std::uint32_t v) {
        // A copy hangs one unit below its border point.
        const bool below = v >= first;
        const std::uint32_t point = below ? std::uint32_t(border[v - first]) : v;
        return glm::vec3(p[point * 2], below ? -1.0f : 0.0f, p[point * 2 + 1]);
    };
    float area = 0.0f;
    for (std::size_t t = 0; t < index.size(); t += 3) {
        const glm::vec3 a = at(index[t]);
        const glm::vec3 normal = glm::cross(at(index[t + 1]) - a, at(index[t + 2]) - a);
        // Outward: away from the grid's centre, horizontal.
        const glm::vec3 centre(0.5f, a.y, 0.5f);
        EXPECT_GT(glm::dot(normal, a - centre), 0.0f) << "wall " << t / 3 << " faces inward";
        EXPECT_EQ(normal.y, 0.0f);
        area += 0.5f * glm::length(normal);
    }
    EXPECT_NEAR(area, 4.0f, 1e-5f);
}

} // namespace
} // namespace terrain::detail
