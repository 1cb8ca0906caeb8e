#include <terrain/Error.hpp>
#include <terrain/Frustum.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/LodMorph.hpp>
#include <terrain/LodQuadtree.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace terrain {
namespace {

struct Pose {
    glm::vec3 eye;
    glm::vec3 target;
};

glm::mat4 projectionOf() {
    return glm::perspective(glm::radians(45.0f), 4.0f / 3.0f, 0.1f, 100.0f);
}

glm::mat4 viewProjection(const Pose& pose) {
    return projectionOf() * glm::lookAt(pose.eye, pose.target, glm::vec3(0.0f, 1.0f, 0.0f));
}

// The screen of viewProjection's camera drawing into a target `height` pixels high.
LodScreen screenOf(int height) {
    return LodScreen::fromProjection(projectionOf(), height);
}

// Poses over a 12.8-unit island: the reference camera, low and looking across, high and looking
// down, from outside the field, and just above the ground looking along an axis.
const Pose kPoses[] = {
    {{-3.0f, 3.0f, -3.0f}, {6.4f, 0.0f, 6.4f}},  {{6.0f, 1.2f, 5.0f}, {12.0f, 0.5f, 9.0f}},
    {{6.4f, 9.0f, 6.4f}, {6.5f, 0.0f, 6.3f}},    {{15.0f, 2.0f, 3.0f}, {2.0f, 0.0f, 9.0f}},
    {{2.0f, 0.4f, 11.0f}, {12.0f, 0.0f, 11.0f}},
};

struct Rect {
    int x0, z0, x1, z1;
};

Rect rectOf(const LodPatch& p) {
    const int size = p.quads * p.step;
    return {p.origin.x, p.origin.y, p.origin.x + size, p.origin.y + size};
}

// The morphed vertices of patch p on the segment of its border from (ax, az) to (bx, bz)
// (axis-aligned, endpoints on the patch's grid).
std::vector<MorphedVertex> borderVertices(const Heightfield& field, const LodQuadtree& tree,
                                          const LodPatch& p, int ax, int az, int bx, int bz,
                                          const glm::vec3& eye) {
    std::vector<MorphedVertex> out;
    const int dx = bx > ax ? p.step : 0;
    const int dz = bz > az ? p.step : 0;
    for (int x = ax, z = az; x <= bx && z <= bz; x += dx, z += dz) {
        const glm::ivec2 local((x - p.origin.x) / p.step, (z - p.origin.y) / p.step);
        out.push_back(morphedVertex(field, tree, p, local, eye));
        if (dx == 0 && dz == 0) {
            break;
        }
    }
    return out;
}

bool containsPoint(const std::vector<MorphedVertex>& set, const glm::vec3& q, float eps) {
    return std::any_of(set.begin(), set.end(), [&](const MorphedVertex& v) {
        return glm::all(glm::lessThanEqual(glm::abs(v.position - q), glm::vec3(eps)));
    });
}

struct CrackStats {
    int sharedEdges = 0;
    int levelTransitions = 0;
    int wouldCrackWithoutMorph = 0;
    int partialMorphs = 0;
};

// For every pair of patches sharing a border segment, the two borders after morphing must be the
// same point set (both are monotone polylines along the segment, so equal sets mean equal
// lines: no crack, no T-junction gap).
void expectNoCracks(const Heightfield& field, const LodQuadtree& tree, const LodSelection& sel,
                    const glm::vec3& eye, CrackStats& stats) {
    const float eps = 1e-4f;
    const auto& ps = sel.patches;
    for (std::size_t a = 0; a < ps.size(); ++a) {
        for (std::size_t b = 0; b < ps.size(); ++b) {
            if (a == b) {
                continue;
            }
            const Rect ra = rectOf(ps[a]);
            const Rect rb = rectOf(ps[b]);
            int ax = 0, az = 0, bx = 0, bz = 0;
            if (ra.x1 == rb.x0) { // b is right of a: vertical shared segment
                az = std::max(ra.z0, rb.z0);
                bz = std::min(ra.z1, rb.z1);
                ax = bx = ra.x1;
            } else if (ra.z1 == rb.z0) { // b is below a
                ax = std::max(ra.x0, rb.x0);
                bx = std::min(ra.x1, rb.x1);
                az = bz = ra.z1;
            } else {
                continue;
            }
            if (bx - ax <= 0 && bz - az <= 0) {
                continue; // corner contact or no overlap
            }
            // Only the part inside the field can show a crack.
            if (ax > field.width() - 1 || az > field.height() - 1) {
                continue;
            }
            ++stats.sharedEdges;
            const auto va = borderVertices(field, tree, ps[a], ax, az, bx, bz, eye);
            const auto vb = borderVertices(field, tree, ps[b], ax, az, bx, bz, eye);
            for (const MorphedVertex& v : va) {
                ASSERT_TRUE(containsPoint(vb, v.position, eps))
                    << "crack: patch level " << ps[a].level << " at " << ps[a].origin.x << ","
                    << ps[a].origin.y << " vertex " << v.position.x << "," << v.position.y << ","
                    << v.position.z << " not on level " << ps[b].level << " patch at "
                    << ps[b].origin.x << "," << ps[b].origin.y;
            }
            for (const MorphedVertex& v : vb) {
                ASSERT_TRUE(containsPoint(va, v.position, eps));
            }
            ASSERT_LE(std::abs(ps[a].level - ps[b].level), 1);
            if (ps[a].level + 1 == ps[b].level) {
                ++stats.levelTransitions;
                // Without the morph the fine border's odd vertices would sit at their own heights,
                // off the coarse border line: count the edges where that would open a gap.
                const LodPatch& fine = ps[a];
                for (int x = ax, z = az; x <= bx && z <= bz;) {
                    const bool odd = ((x - fine.origin.x) / fine.step) % 2 != 0 ||
                                     ((z - fine.origin.y) / fine.step) % 2 != 0;
                    if (odd && x < field.width() - 1 && z < field.height() - 1) {
                        const float own = field.sample(z, x);
                        const float across =
                            0.5f *
                            (field.sample(z - (bz > az ? fine.step : 0),
                                          x - (bx > ax ? fine.step : 0)) +
                             field.sample(
                                 std::min(z + (bz > az ? fine.step : 0), field.height() - 1),
                                 std::min(x + (bx > ax ? fine.step : 0), field.width() - 1)));
                        if (std::abs(own - across) > 1e-3f) {
                            ++stats.wouldCrackWithoutMorph;
                            break;
                        }
                    }
                    x += bx > ax ? fine.step : 0;
                    z += bz > az ? fine.step : 0;
                    if (bx == ax && bz == az) {
                        break;
                    }
                }
            }
        }
        // Interior vertices morphing part way show the morph band is in use.
        const LodPatch& p = ps[a];
        const MorphedVertex mid =
            morphedVertex(field, tree, p, {p.quads / 2 + 1, p.quads / 2 + 1}, eye);
        stats.partialMorphs += mid.morph > 0.0f && mid.morph < 1.0f ? 1 : 0;
    }
}

TEST(LodTest, MorphVertexMovesOddVerticesToTheCoarserGrid) {
    // Level 2 (step 4): 8 is even and stays, 12 is odd and slides to 8.
    EXPECT_EQ(morphVertex({8.0f, 12.0f}, 4.0f, 1.0f), glm::vec2(8.0f, 8.0f));
    EXPECT_EQ(morphVertex({8.0f, 12.0f}, 4.0f, 0.0f), glm::vec2(8.0f, 12.0f));
    EXPECT_EQ(morphVertex({12.0f, 4.0f}, 4.0f, 0.5f), glm::vec2(10.0f, 2.0f));
    EXPECT_EQ(morphVertex({3.0f, 0.0f}, 1.0f, 0.25f), glm::vec2(2.75f, 0.0f));
    EXPECT_FLOAT_EQ(morphFactor(5.0f, 4.0f, 8.0f), 0.25f);
    EXPECT_FLOAT_EQ(morphFactor(1.0f, 4.0f, 8.0f), 0.0f);
    EXPECT_FLOAT_EQ(morphFactor(9.0f, 4.0f, 8.0f), 1.0f);
    EXPECT_FLOAT_EQ(morphFactor(1e30f, 3e38f, 3e38f), 0.0f); // top level never morphs
}

TEST(LodTest, FrustumClassifiesPointsAndBoxes) {
    const Pose pose{{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}};
    const Frustum f(viewProjection(pose));
    EXPECT_TRUE(f.contains({0.0f, 0.0f, -10.0f}));
    EXPECT_FALSE(f.contains({0.0f, 0.0f, 10.0f}));   // behind
    EXPECT_FALSE(f.contains({0.0f, 0.0f, -150.0f})); // past far
    EXPECT_FALSE(f.contains({0.0f, 0.0f, -0.05f}));  // before near
    EXPECT_FALSE(f.contains({50.0f, 0.0f, -10.0f})); // right of the view
    EXPECT_EQ(f.classify({-1.0f, -1.0f, -11.0f}, {1.0f, 1.0f, -9.0f}),
              Frustum::Containment::Inside);
    EXPECT_EQ(f.classify({-1.0f, -1.0f, 5.0f}, {1.0f, 1.0f, 9.0f}), Frustum::Containment::Outside);
    EXPECT_EQ(f.classify({-100.0f, -1.0f, -11.0f}, {1.0f, 1.0f, -9.0f}),
              Frustum::Containment::Intersects);
    EXPECT_TRUE(Frustum().contains({1e9f, -1e9f, 3.0f}));
}

TEST(LodTest, NodeBoundsMatchTheSamples) {
    const Heightfield field = generateIsland({.seed = 9, .width = 101, .height = 67});
    const LodQuadtree tree(field, {.patchSize = 8});
    ASSERT_EQ(tree.levels(), 5); // 100 quads: 8, 16, 32, 64, 128
    for (int l = 0; l < tree.levels(); ++l) {
        const int size = tree.nodeSize(l);
        EXPECT_EQ(tree.nodesX(l), (100 + size - 1) / size);
        EXPECT_EQ(tree.nodesZ(l), (66 + size - 1) / size);
        for (int z = 0; z < tree.nodesZ(l); ++z) {
            for (int x = 0; x < tree.nodesX(l); ++x) {
                float lo = 1e30f;
                float hi = -1e30f;
                for (int i = z * size; i <= std::min(z * size + size, 66); ++i) {
                    for (int j = x * size; j <= std::min(x * size + size, 100); ++j) {
                        lo = std::min(lo, field.sample(i, j));
                        hi = std::max(hi, field.sample(i, j));
                    }
                }
                EXPECT_EQ(tree.nodeHeights(l, x, z), glm::vec2(lo, hi))
                    << l << ":" << x << "," << z;
            }
        }
    }
    EXPECT_EQ(tree.nodesX(4), 1);
    EXPECT_EQ(tree.nodeHeights(4, 0, 0), glm::vec2(field.minHeight(), field.maxHeight()));
}

TEST(LodTest, LodHeightBoundsContainEveryVertexDistancePoint) {
    // An odd, non-square field whose edges are not on the LOD grid.
    const Heightfield field = generateIsland({.seed = 9, .width = 301, .height = 187});
    const LodQuadtree tree(field, {.patchSize = 8});
    const int g = tree.lodSpacing();
    EXPECT_EQ(g, 32);
    ASSERT_EQ(tree.lodGridX(), 300 / 32 + 2); // 0, 32, ..., 288 and the edge
    ASSERT_EQ(tree.lodGridZ(), 186 / 32 + 2);
    // Grid points are means of the samples within half a spacing (clipped to the field);
    // between them the height is bilinear.
    auto windowMean = [&](int x, int z) {
        double sum = 0.0;
        int n = 0;
        for (int i = std::max(0, z - g / 2); i < std::min(187, z + g / 2); ++i) {
            for (int j = std::max(0, x - g / 2); j < std::min(301, x + g / 2); ++j) {
                sum += field.sample(i, j);
                ++n;
            }
        }
        return float(sum / n);
    };
    EXPECT_NEAR(tree.lodHeight({64.0f, 96.0f}), windowMean(64, 96), 1e-4f);
    EXPECT_NEAR(tree.lodHeight({0.0f, 0.0f}), windowMean(0, 0), 1e-4f);
    // The last column's windows lie past the field's edge: they repeat the column before.
    EXPECT_NEAR(tree.lodGrid().back(), windowMean(288, 192), 1e-4f);
    const float a = windowMean(32, 0);
    const float b = windowMean(64, 0);
    EXPECT_NEAR(tree.lodHeight({40.0f, 0.0f}), a + (b - a) * 0.25f, 1e-4f);
    for (int l = 0; l < tree.levels(); ++l) {
        const int size = tree.nodeSize(l);
        for (int z = 0; z < tree.nodesZ(l); ++z) {
            for (int x = 0; x < tree.nodesX(l); ++x) {
                const glm::vec2 bounds = tree.nodeLodHeights(l, x, z);
                float lo = 1e30f;
                float hi = -1e30f;
                for (int i = z * size; i <= std::min(z * size + size, 186); ++i) {
                    for (int j = x * size; j <= std::min(x * size + size, 300); ++j) {
                        const float h = tree.lodHeight({float(j), float(i)});
                        lo = std::min(lo, h);
                        hi = std::max(hi, h);
                    }
                }
                // Every vertex's point is inside, and the bounds are tight (reached).
                EXPECT_NEAR(bounds.x, lo, 1e-5f) << l << ":" << x << "," << z;
                EXPECT_NEAR(bounds.y, hi, 1e-5f) << l << ":" << x << "," << z;
            }
        }
    }
}

TEST(LodTest, FineLevelBoxesAreAboutAsTallAsTheyAreWide) {
    // The 8193^2 island's leaves are 0.05 units wide with up to 0.4 units of relief; the LOD
    // heights keep their distance boxes near their width, so ranges are not inflated.
    const Heightfield field = generateIsland({.seed = 1, .width = 4097});
    const LodQuadtree tree(field);
    for (int l = 0; l < 3; ++l) {
        const float width = float(tree.nodeSize(l)) * field.spacing().x;
        float relief = 0.0f;
        for (int z = 0; z < tree.nodesZ(l); ++z) {
            for (int x = 0; x < tree.nodesX(l); ++x) {
                const glm::vec2 h = tree.nodeHeights(l, x, z);
                relief = std::max(relief, h.y - h.x);
            }
        }
        EXPECT_LT(tree.maxDiagonal(l), 3.0f * width) << "level " << l;
        EXPECT_GT(relief, 2.0f * width) << "the true heights would inflate level " << l;
    }
}

TEST(LodTest, RangesKeepTheNoCrackCondition) {
    const Heightfield field = generateIsland({.seed = 2, .width = 1025, .octaves = 4});
    const LodQuadtree tree(field);
    for (const LodSettings settings : {LodSettings{}, LodSettings{.finestRange = 0.01f},
                                       LodSettings{.finestRange = 3.0f, .morphFraction = 0.6f}}) {
        std::vector<float> range;
        std::vector<glm::vec2> morph;
        tree.ranges(settings, range, morph);
        ASSERT_EQ(int(range.size()), tree.levels());
        for (int l = 0; l + 1 < tree.levels(); ++l) {
            EXPECT_GE(range[std::size_t(l) + 1], 2.0f * range[std::size_t(l)]);
            // Level L+1 must not have started morphing where level-L geometry can be.
            EXPECT_GE(morph[std::size_t(l) + 1].x, range[std::size_t(l)] + tree.maxDiagonal(l));
            EXPECT_LT(morph[std::size_t(l)].x, morph[std::size_t(l)].y);
            EXPECT_LE(morph[std::size_t(l)].y, range[std::size_t(l)]);
        }
        EXPECT_EQ(morph.back().x, morph.back().y);
    }
    std::vector<float> r;
    std::vector<glm::vec2> m;
    EXPECT_THROW(tree.ranges({.morphFraction = 1.0f}, r, m), Error);
}

TEST(LodTest, NoCracksAtAnyLevelTransition) {
    CrackStats stats;
    // A power-of-two-plus-one island and a non-square, odd-sized one (nodes past the border).
    const Heightfield square = generateIsland({.seed = 4, .width = 1025, .octaves = 5});
    const Heightfield odd =
        generateIsland({.seed = 5, .width = 700, .height = 531, .worldSize = 12.8f});
    for (const Heightfield* field : {&square, &odd}) {
        const LodQuadtree tree(*field, {.patchSize = 16});
        LodSelection sel;
        for (const Pose& pose : kPoses) {
            for (const LodSettings settings :
                 {LodSettings{}, LodSettings{.finestRange = 0.5f, .morphFraction = 0.5f}}) {
                tree.select(viewProjection(pose), pose.eye, settings, sel);
                ASSERT_FALSE(sel.patches.empty());
                expectNoCracks(*field, tree, sel, pose.eye, stats);
            }
            // Screen-space ranges, at a small and a large target.
            for (int pixels : {96, 1080}) {
                tree.select(viewProjection(pose), pose.eye, {}, sel, screenOf(pixels));
                ASSERT_FALSE(sel.patches.empty());
                expectNoCracks(*field, tree, sel, pose.eye, stats);
            }
        }
    }
    // The check must have seen real transitions where an unmorphed border would crack.
    EXPECT_GT(stats.sharedEdges, 1000);
    EXPECT_GT(stats.levelTransitions, 100);
    EXPECT_GT(stats.wouldCrackWithoutMorph, 50);
    EXPECT_GT(stats.partialMorphs, 20);
}

TEST(LodTest, SelectionTilesTheFieldAndCulledPatchesAreOutside) {
    const Heightfield field = generateIsland({.seed = 6, .width = 777, .height = 901});
    const LodQuadtree tree(field, {.patchSize = 16});
    LodSelection sel;
    int culledTotal = 0;
    for (const Pose& pose : kPoses) {
        const glm::mat4 vp = viewProjection(pose);
        tree.select(vp, pose.eye, {}, sel);
        // Drawn + culled cover every cell of the field exactly once (no holes, no overlaps).
        const int cell = tree.patchSize() / 2;
        const int cw = (field.width() - 1 + cell - 1) / cell;
        const int ch = (field.height() - 1 + cell - 1) / cell;
        std::vector<int> cover(std::size_t(cw) * std::size_t(ch), 0);
        for (const auto* list : {&sel.patches, &sel.culled}) {
            for (const LodPatch& p : *list) {
                const Rect r = rectOf(p);
                ASSERT_EQ(r.x0 % cell, 0);
                ASSERT_EQ(r.z0 % cell, 0);
                for (int z = r.z0 / cell; z < std::min(r.z1 / cell, ch); ++z) {
                    for (int x = r.x0 / cell; x < std::min(r.x1 / cell, cw); ++x) {
                        ++cover[std::size_t(z) * std::size_t(cw) + std::size_t(x)];
                    }
                }
            }
        }
        for (int c : cover) {
            ASSERT_EQ(c, 1);
        }
        // Every terrain vertex under a culled patch projects outside the clip volume.
        for (const LodPatch& p : sel.culled) {
            const Rect r = rectOf(p);
            const int stride = std::max(1, p.step / 2);
            for (int i = r.z0; i <= std::min(r.z1, field.height() - 1); i += stride) {
                for (int j = r.x0; j <= std::min(r.x1, field.width() - 1); j += stride) {
                    const glm::vec4 c = vp * glm::vec4(field.position(i, j), 1.0f);
                    const bool inside =
                        std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && std::abs(c.z) <= c.w;
                    ASSERT_FALSE(inside)
                        << "sample " << i << "," << j << " of a culled patch is visible";
                }
            }
        }
        culledTotal += int(sel.culled.size());
        // Without culling nothing is culled and the tiling still holds.
        LodSelection all;
        tree.select(vp, pose.eye, {.frustumCull = false}, all);
        EXPECT_TRUE(all.culled.empty());
        EXPECT_GE(all.triangleCount(), sel.triangleCount());
    }
    EXPECT_GT(culledTotal, 20);
}

// The reference-sized island resampled (bilinear) to size x size samples over the same 12.8 world
// units: an 8193^2 field in a fraction of the time a full noise evaluation would take.
Heightfield resampledIsland(const Heightfield& base, int size) {
    std::vector<float> samples(std::size_t(size) * std::size_t(size));
    const float toBase = float(base.width() - 1) / float(size - 1);
    for (int i = 0; i < size; ++i) {
        for (int j = 0; j < size; ++j) {
            samples[std::size_t(i) * std::size_t(size) + std::size_t(j)] =
                base.heightAtSample(float(j) * toBase, float(i) * toBase);
        }
    }
    return Heightfield::fromSamples(size, size, std::move(samples),
                                    {.horizontalScale = 12.8f / float(size - 1)});
}

TEST(LodTest, TriangleCountStaysWithinBudgetAsTheFieldGrows) {
    // The same 12.8-unit island at 257^2 .. 8193^2 samples, seen from the reference camera. Each
    // level adds about the same number of triangles (a band of patches at 2^L spacing between
    // range(L-1) and range(L), both doubling), so the count grows with the number of levels (4 at
    // 257^2, 9 at 8193^2), not with the samples: 64x the samples must stay within a fixed budget.
    constexpr std::size_t kBudget = 150'000;
    const Pose pose = kPoses[0];
    const glm::mat4 vp = viewProjection(pose);
    const Heightfield base = generateIsland({.seed = 1, .width = 257});
    std::size_t smallest = 0;
    for (int size : {257, 2049, 8193}) {
        const Heightfield field = resampledIsland(base, size);
        const LodQuadtree tree(field);
        LodSelection sel;
        tree.select(vp, pose.eye, {}, sel);
        const std::size_t triangles = sel.triangleCount();
        const std::size_t full = std::size_t(size - 1) * std::size_t(size - 1) * 2;
        EXPECT_LE(triangles, kBudget) << size;
        if (size == 257) {
            smallest = triangles;
        } else {
            // Growth with the levels is mild too: 5 more levels may not quadruple the 257^2 count.
            EXPECT_LE(triangles, 4 * smallest) << size;
        }
        if (size == 8193) {
            EXPECT_LT(triangles, full / 1000) << "8193^2 should draw < 0.1% of its triangles";
        }
        std::printf("  %5d^2: %zu patches, %zu triangles (full mesh %zu), %d levels\n", size,
                    sel.patches.size(), triangles, full, tree.levels());
    }
    EXPECT_GT(smallest, 1000u);
}

TEST(LodTest, ScreenSpaceRangesPutVerticesTheRequestedPixelsApart) {
    const Heightfield field = generateIsland({.seed = 2, .width = 4097});
    const LodQuadtree tree(field);
    const LodScreen screen = screenOf(600);
    // 45 degrees: 1 / tan(22.5 deg) * 600 / 2 pixels per unit at distance 1.
    EXPECT_NEAR(screen.pixelsPerUnit, 724.26f, 0.01f);
    EXPECT_FALSE(screen.orthographic);
    std::vector<float> range;
    std::vector<glm::vec2> morph;
    tree.ranges({.vertexSpacingPixels = 6.0f}, range, morph, screen);
    // At range(0), full-resolution vertices (horizontalScale apart) are 6 pixels apart.
    EXPECT_NEAR(field.spacing().x * screen.pixelsPerUnit / range[0], 6.0f, 1e-3f);
    // Twice the pixels (or half the spacing) doubles every range the crack rule leaves alone.
    std::vector<float> large;
    tree.ranges({.vertexSpacingPixels = 6.0f}, large, morph, screenOf(1200));
    EXPECT_NEAR(large[0], 2.0f * range[0], 1e-4f * range[0]);
    std::vector<float> fine;
    tree.ranges({.vertexSpacingPixels = 3.0f}, fine, morph, screen);
    EXPECT_EQ(fine[0], large[0]);
    // An explicit finestRange wins over the screen; no screen keeps the world default.
    tree.ranges({.finestRange = 1.5f}, range, morph, screen);
    EXPECT_EQ(range[0], 1.5f);
    tree.ranges({}, range, morph);
    EXPECT_FLOAT_EQ(range[0], 4.0f * float(tree.patchSize()) * field.spacing().x);
}

TEST(LodTest, ScreenSpaceTrianglesFollowTheTargetNotTheField) {
    // With the screen known, a 4x larger target (2x each way) draws about 4x the triangles, and
    // the field's size hardly matters once its samples are finer than the target's pixels.
    const Pose pose = kPoses[0];
    const Heightfield base = generateIsland({.seed = 1, .width = 257});
    auto triangles = [&](int size, int pixels) {
        const Heightfield field = resampledIsland(base, size);
        const LodQuadtree tree(field);
        LodSelection sel;
        tree.select(viewProjection(pose), pose.eye, {}, sel, screenOf(pixels));
        return double(sel.triangleCount());
    };
    const double at600 = triangles(8193, 600);
    const double at1200 = triangles(8193, 1200);
    EXPECT_GT(at1200 / at600, 2.5);
    EXPECT_LT(at1200 / at600, 5.5);
    EXPECT_LT(triangles(8193, 600) / triangles(4097, 600), 1.3);
}

TEST(LodTest, OrthographicScreenDrawsOneUniformLevelWhateverTheEye) {
    const Heightfield field = generateIsland({.seed = 3, .width = 2049});
    const LodQuadtree tree(field, {.patchSize = 16});
    // A 12.8-unit field seen whole in a 512-pixel orthographic map: 40 pixels per unit, so
    // full-resolution vertices (1/160 unit apart) are 0.25 pixels apart; 1.5 pixels needs level 3
    // (2 pixels apart; level 2 has 1).
    const glm::mat4 projection = glm::ortho(-6.4f, 6.4f, -6.4f, 6.4f, 0.1f, 50.0f);
    const LodScreen screen = LodScreen::fromProjection(projection, 512);
    EXPECT_TRUE(screen.orthographic);
    EXPECT_NEAR(screen.pixelsPerUnit, 40.0f, 1e-4f);
    const LodSettings settings{.vertexSpacingPixels = 1.5f};
    EXPECT_EQ(tree.uniformLevel(settings, screen), 3);
    const glm::mat4 view =
        glm::lookAt(glm::vec3(6.4f, 20.0f, 6.4f), glm::vec3(6.4f, 0.0f, 6.4f), glm::vec3(0, 0, 1));
    LodSelection first;
    tree.select(projection * view, {0.0f, 1.0f, 0.0f}, settings, first, screen);
    ASSERT_FALSE(first.patches.empty());
    std::size_t cells = 0;
    for (const LodPatch& p : first.patches) {
        EXPECT_EQ(p.level, 3);
        EXPECT_EQ(p.quads, tree.patchSize());
        cells += std::size_t(p.quads) * std::size_t(p.quads);
        EXPECT_GT(p.morphStart, 1e30f) << "a uniform level does not morph";
    }
    EXPECT_EQ(cells, std::size_t(2048 / 8) * std::size_t(2048 / 8)) << "the whole field";
    LodSelection second;
    tree.select(projection * view, {12.0f, 0.2f, 12.0f}, settings, second, screen);
    // The same patches (the traversal order follows the eye).
    auto origins = [](const LodSelection& sel) {
        std::vector<std::pair<int, int>> o;
        for (const LodPatch& p : sel.patches) {
            o.emplace_back(p.origin.x, p.origin.y);
        }
        std::sort(o.begin(), o.end());
        return o;
    };
    EXPECT_EQ(origins(second), origins(first));
    // Coarser than the whole field allows: the top level.
    EXPECT_EQ(tree.uniformLevel({.vertexSpacingPixels = 1e6f}, screen), tree.levels() - 1);
}

// A low sun's shadow map sees the ground at a slant, foreshortened along the map's y: its level
// follows the pixels a step across the ground spans, not the view's y scale (which chose a level
// whose vertices were half or a third as far apart as asked).
TEST(LodTest, ASlantedOrthographicViewSpacesVerticesAcrossTheGroundAsAsked) {
    const Heightfield field = generateIsland({.seed = 3, .width = 2049});
    const LodQuadtree tree(field, {.patchSize = 16});
    const glm::vec3 lo = field.worldMin();
    const glm::vec3 hi = field.worldMax();
    const glm::vec3 centre = (lo + hi) * 0.5f;
    const glm::vec3 toSun = glm::normalize(glm::vec3(-9.0f, 4.5f, 9.0f)); // 19.5 degrees up
    const glm::mat4 view = glm::lookAt(centre + toSun * 40.0f, centre, glm::vec3(0, 1, 0));
    glm::vec3 mn(1e30f);
    glm::vec3 mx(-1e30f);
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
        const glm::vec3 p = glm::vec3(view * glm::vec4(corner, 1.0f));
        mn = glm::min(mn, p);
        mx = glm::max(mx, p);
    }
    const glm::mat4 viewProjection =
        glm::ortho(mn.x, mx.x, mn.y, mx.y, -mx.z - 0.5f, -mn.z + 0.5f) * view;
    const Extent map{1024, 1024};
    const LodSettings settings{.vertexSpacingPixels = 8.0f};
    const LodScreen screen = LodScreen::fromOrthographicView(viewProjection, map);
    ASSERT_TRUE(screen.orthographic);
    // The pixels between neighbouring vertices of level L, along x and along z.
    auto apart = [&](int level) {
        auto pixels = [&](glm::vec3 step) {
            const glm::vec4 a = viewProjection * glm::vec4(centre, 1.0f);
            const glm::vec4 b = viewProjection * glm::vec4(centre + step, 1.0f);
            return glm::length(glm::vec2(b - a) * glm::vec2(map.width, map.height) * 0.5f);
        };
        const float s = float(1 << level);
        return std::max(pixels({s * field.spacing().x, 0, 0}),
                        pixels({0, 0, s * field.spacing().y}));
    };
    const int level = tree.uniformLevel(settings, screen);
    ASSERT_GT(level, 0);
    EXPECT_GE(apart(level), 8.0f * 0.999f);
    EXPECT_LT(apart(level - 1), 8.0f) << "the level before is fine enough too";
    // The view's y scale alone asks for a finer level than that.
    EXPECT_LT(tree.uniformLevel(
                  settings,
                  LodScreen::fromProjection(glm::ortho(mn.x, mx.x, mn.y, mx.y, 0.1f, 1.0f), 1024)),
              level);
    // Looking straight down, the two agree.
    const glm::mat4 down = glm::lookAt(centre + glm::vec3(0, 40, 0), centre, glm::vec3(0, 0, 1));
    const glm::mat4 square = glm::ortho(-6.4f, 6.4f, -6.4f, 6.4f, 0.1f, 80.0f);
    EXPECT_NEAR(LodScreen::fromOrthographicView(square * down, map).pixelsPerUnit,
                LodScreen::fromProjection(square, 1024).pixelsPerUnit, 1e-3f);
}

TEST(LodTest, InvalidDescAndSettingsAreErrors) {
    const Heightfield field = generateIsland({.width = 65});
    EXPECT_THROW(LodQuadtree(field, {.patchSize = 48}), Error);
    EXPECT_THROW(LodQuadtree(field, {.patchSize = 2}), Error);
    EXPECT_THROW(LodQuadtree(Heightfield{}), Error);
    const LodQuadtree tree(field);
    LodSelection sel;
    try {
        tree.select(glm::mat4(1.0f), glm::vec3(0.0f), {.finestRange = -1.0f}, sel);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("terrain.lod.finestRange"), std::string::npos);
    }
    try {
        tree.select(glm::mat4(1.0f), glm::vec3(0.0f), {.vertexSpacingPixels = 0.0f}, sel);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("terrain.lod.vertexSpacingPixels"), std::string::npos);
    }
    // A field smaller than one patch is a single leaf that is always drawn.
    const LodQuadtree tiny(generateIsland({.width = 9, .height = 5}));
    EXPECT_EQ(tiny.levels(), 1);
    tiny.select(viewProjection(kPoses[0]), kPoses[0].eye, {}, sel);
    ASSERT_EQ(sel.patches.size(), 1u);
    EXPECT_EQ(sel.patches[0].quads, 32);
}

} // namespace
} // namespace terrain

namespace terrain {
namespace {

// Every `every`-th sample of field (which must be every * k + 1 samples a side), as the resident
// levels of a streamed terrain hold it.
Heightfield coarseCopy(const Heightfield& field, int every) {
    std::vector<float> coarse;
    for (int i = 0; i < field.height(); i += every) {
        for (int j = 0; j < field.width(); j += every) {
            coarse.push_back(field.sample(i, j));
        }
    }
    return Heightfield::fromWorldGrid(
        (field.width() - 1) / every + 1, (field.height() - 1) / every + 1, std::move(coarse),
        field.spacing() * float(every), field.origin(), std::nullopt, "copy");
}

// Every node box of `tree` (from a coarse copy) holds the true heights `exact` stores for it.
void expectBoxesHoldTheTrueHeights(const LodQuadtree& tree, const LodQuadtree& exact) {
    ASSERT_EQ(tree.levels(), exact.levels());
    for (int level = 0; level < tree.levels(); ++level) {
        ASSERT_EQ(tree.nodesX(level), exact.nodesX(level));
        for (int z = 0; z < tree.nodesZ(level); ++z) {
            for (int x = 0; x < tree.nodesX(level); ++x) {
                const glm::vec2 box = tree.nodeHeights(level, x, z);
                const glm::vec2 truth = exact.nodeHeights(level, x, z);
                ASSERT_LE(box.x, truth.x) << "level " << level << " node " << x << ", " << z;
                ASSERT_GE(box.y, truth.y) << "level " << level << " node " << x << ", " << z;
            }
        }
    }
}

// A tree over a field known only through a coarse copy (a streamed terrain's): its boxes hold the
// true heights of the nodes they stand for, so frustum culling never drops a patch in view.
TEST(LodTest, ATreeFromACoarseCopyHasBoxesThatHoldTheTrueHeights) {
    const Heightfield field = generateIsland({.seed = 4, .width = 1025});
    // Every 16th sample, as the resident levels of a 1025^2 field in 128-quad tiles hold it.
    const Heightfield copy = coarseCopy(field, 16);
    const LodQuadtree tree(field.width(), field.height(), field.spacing(), copy);
    const LodQuadtree exact(field);
    EXPECT_EQ(tree.width(), 1025);
    EXPECT_EQ(tree.spacing(), field.spacing());
    EXPECT_EQ(tree.origin(), field.origin());
    EXPECT_EQ(tree.firstStoredLevel(), 0); // a leaf spans two cells of the copy
    expectBoxesHoldTheTrueHeights(tree, exact);
    // The distance reference follows the field: within a tenth of its relief everywhere.
    const float relief = field.maxHeight() - field.minHeight();
    for (float g = 0.0f; g <= 1024.0f; g += 64.0f) {
        EXPECT_NEAR(tree.lodHeight({g, g}), exact.lodHeight({g, g}), 0.1f * relief) << g;
    }
}

// A copy coarser than the leaves: the levels whose nodes are smaller than its cells are not
// stored (their boxes are their ancestors'), and their diagonals are bounded from the LOD grid,
// so the ranges still close every crack.
TEST(LodTest, ATreeFromACopyCoarserThanItsLeavesStoresOnlyWhatTheCopyKnows) {
    const Heightfield field = generateIsland({.seed = 4, .width = 1025, .octaves = 5});
    const Heightfield copy = coarseCopy(field, 128); // 9 x 9
    const LodQuadtree tree(field.width(), field.height(), field.spacing(), copy, {.patchSize = 16});
    ASSERT_EQ(tree.firstStoredLevel(), 3); // 16 << 3 = 128 samples: one cell of the copy
    EXPECT_EQ(tree.lodSpacing(), 128);
    expectBoxesHoldTheTrueHeights(tree, LodQuadtree(field, {.patchSize = 16}));
    for (int level = 0; level < tree.firstStoredLevel(); ++level) {
        const int size = tree.nodeSize(level);
        float largest = 0.0f;
        for (int z = 0; z < tree.nodesZ(level); ++z) {
            for (int x = 0; x < tree.nodesX(level); ++x) {
                // The node's box is its ancestor's; its LOD heights its own.
                EXPECT_EQ(tree.nodeHeights(level, x, z),
                          tree.nodeHeights(3, x >> (3 - level), z >> (3 - level)));
                const glm::vec2 lod = tree.nodeLodHeights(level, x, z);
                const glm::vec3 extent(float(size) * field.spacing().x,
                                       LodQuadtree::kLodVerticalWeight * (lod.y - lod.x),
                                       float(size) * field.spacing().y);
                largest = std::max(largest, glm::length(extent));
            }
        }
        EXPECT_GE(tree.maxDiagonal(level), largest) << "level " << level;
        EXPECT_LE(tree.maxDiagonal(level), 1.5f * largest) << "level " << level;
    }
    CrackStats stats;
    LodSelection sel;
    for (const Pose& pose : kPoses) {
        for (int pixels : {96, 1080}) {
            tree.select(viewProjection(pose), pose.eye, {}, sel, screenOf(pixels));
            ASSERT_FALSE(sel.patches.empty());
            expectNoCracks(field, tree, sel, pose.eye, stats);
        }
    }
    EXPECT_GT(stats.levelTransitions, 50);
    EXPECT_GT(stats.wouldCrackWithoutMorph, 20);
}

// What makes a raster of any size streamable: the tree over it holds what its coarse copy knows,
// not a box for every leaf (at 432000^2 that would be 182 million of them, 2.9 GB).
TEST(LodTest, ATreeOverA432000SquareRasterHoldsAboutWhatA32769SquareOneDoes) {
    const Heightfield island = generateIsland({.seed = 4, .width = 257});
    constexpr float kPixel = 30.0f; // metres
    auto treeOver = [&](int samples) {
        const float cell = float(samples - 1) * kPixel / 256.0f;
        std::vector<float> heights(island.heights().begin(), island.heights().end());
        for (float& h : heights) {
            h *= 1000.0f; // about 1 km of relief
        }
        const Heightfield copy = Heightfield::fromWorldGrid(
            257, 257, std::move(heights), glm::vec2(cell), glm::vec2(0.0f), std::nullopt, "copy");
        return std::make_pair(LodQuadtree(samples, samples, glm::vec2(kPixel), copy), copy);
    };
    const auto [small, smallCopy] = treeOver(32769);
    const auto [big, bigCopy] = treeOver(432001);
    EXPECT_EQ(big.levels(), 15);
    EXPECT_LT(big.memoryBytes(), 4u << 20);
    EXPECT_LE(big.memoryBytes(), 2 * small.memoryBytes());
    // Seen from 1.5 km above the middle, 800 x 600: full detail under the eye, a bounded number of
    // patches, and drawn plus culled patches cover the raster's area exactly.
    const glm::vec2 centre(432000.0f * kPixel / 2.0f);
    const glm::vec3 eye(centre.x, bigCopy.heightAt(centre.x, centre.y) + 1500.0f, centre.y);
    const glm::mat4 projection = glm::perspective(glm::radians(45.0f), 4.0f / 3.0f, 1.0f, 2e7f);
    const glm::mat4 vp =
        projection * glm::lookAt(eye, eye + glm::vec3(1.0f, -0.3f, 0.2f), glm::vec3(0, 1, 0));
    LodSelection sel;
    big.select(vp, eye, {}, sel, LodScreen::fromProjection(projection, 600));
    EXPECT_TRUE(std::any_of(sel.patches.begin(), sel.patches.end(),
                            [](const LodPatch& p) { return p.level == 0; }));
    EXPECT_LT(sel.patches.size(), 3000u);
    long long area = 0;
    for (const auto* list : {&sel.patches, &sel.culled}) {
        for (const LodPatch& p : *list) {
            const Rect r = rectOf(p);
            area += (std::min(r.x1, 432000) - r.x0) *
                    static_cast<long long>(std::min(r.z1, 432000) - r.z0);
        }
    }
    EXPECT_EQ(area, 432000LL * 432000LL);
}

} // namespace
} // namespace terrain
