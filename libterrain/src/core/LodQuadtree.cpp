#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/LodQuadtree.hpp>

#include "core/DescCheck.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace terrain {

void LodQuadtreeDesc::validate() const {
    const bool power = patchSize > 0 && (patchSize & (patchSize - 1)) == 0;
    if (patchSize != 0 && (!power || patchSize < 4 || patchSize > 256)) {
        throw Error(ErrorCode::InvalidValue,
                    "terrain.lodTree.patchSize: " + std::to_string(patchSize) +
                        " is invalid; use a power of two in 4..256, or 0 for 32");
    }
}

void LodSettings::validate() const {
    if (!std::isfinite(finestRange) || finestRange < 0.0f) {
        throw Error(ErrorCode::InvalidValue,
                    "terrain.lod.finestRange: " + detail::formatValue(finestRange) +
                        " is invalid; use a positive world distance, or 0 for 4 leaf-node widths");
    }
    if (!(std::isfinite(vertexSpacingPixels) && vertexSpacingPixels > 0.0f)) {
        throw Error(ErrorCode::InvalidValue,
                    "terrain.lod.vertexSpacingPixels: " + detail::formatValue(vertexSpacingPixels) +
                        " is invalid; use a positive number of pixels, e.g. 6");
    }
    if (!(morphFraction > 0.0f && morphFraction < 1.0f)) {
        throw Error(ErrorCode::InvalidValue,
                    "terrain.lod.morphFraction: " + detail::formatValue(morphFraction) +
                        " is invalid; use a share of the distance band in (0, 1), e.g. 0.3");
    }
}

void LodQuadtree::initLevels(int width, int height, glm::vec2 spacing, glm::vec2 origin,
                             const LodQuadtreeDesc& desc, double storedNodeSamples) {
    m_width = width;
    m_height = height;
    m_spacing = spacing;
    m_origin = origin;
    m_patchSize = desc.patchSize == 0 ? LodQuadtreeDesc::kDefaultPatchSize : desc.patchSize;

    const int quads = std::max(m_width, m_height) - 1;
    int top = 0;
    while ((static_cast<long long>(m_patchSize) << top) < quads) {
        ++top;
    }
    if (top + 1 > LodQuadtreeDesc::kMaxLevels) {
        throw Error(ErrorCode::LimitExceeded,
                    "LodQuadtree: a " + std::to_string(m_width) + "x" + std::to_string(m_height) +
                        " field needs " + std::to_string(top + 1) + " levels, more than " +
                        std::to_string(LodQuadtreeDesc::kMaxLevels) + "; use a larger patchSize");
    }
    m_levels.resize(std::size_t(top) + 1);
    m_firstStored = 0;
    while (m_firstStored < top && double(nodeSize(m_firstStored)) < storedNodeSamples) {
        ++m_firstStored;
    }
    for (int l = 0; l <= top; ++l) {
        Level& lv = m_levels[std::size_t(l)];
        const long long size = static_cast<long long>(m_patchSize) << l;
        lv.nodesX = int((m_width - 1 + size - 1) / size);
        lv.nodesZ = int((m_height - 1 + size - 1) / size);
        if (l < m_firstStored) {
            continue;
        }
        lv.bounds.assign(
            std::size_t(lv.nodesX) * std::size_t(lv.nodesZ),
            glm::vec2(std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest()));
    }
}

void LodQuadtree::finishLevels() {
    const int top = levels() - 1;
    // Parents: union of the (up to four) children.
    for (int l = m_firstStored + 1; l <= top; ++l) {
        const Level& child = m_levels[std::size_t(l) - 1];
        Level& lv = m_levels[std::size_t(l)];
        for (int z = 0; z < child.nodesZ; ++z) {
            for (int x = 0; x < child.nodesX; ++x) {
                const glm::vec2 c =
                    child.bounds[std::size_t(z) * std::size_t(child.nodesX) + std::size_t(x)];
                glm::vec2& b =
                    lv.bounds[std::size_t(z / 2) * std::size_t(lv.nodesX) + std::size_t(x / 2)];
                b.x = std::min(b.x, c.x);
                b.y = std::max(b.y, c.y);
            }
        }
    }
    for (int l = m_firstStored; l <= top; ++l) {
        Level& lv = m_levels[std::size_t(l)];
        const int size = nodeSize(l);
        lv.lodBounds.resize(lv.bounds.size());
        float diag = 0.0f;
        for (int z = 0; z < lv.nodesZ; ++z) {
            for (int x = 0; x < lv.nodesX; ++x) {
                const glm::vec2 range = lodRange(x * size, z * size, size);
                lv.lodBounds[std::size_t(z) * std::size_t(lv.nodesX) + std::size_t(x)] = range;
                glm::vec3 lo;
                glm::vec3 hi;
                box(x * size, z * size, size, range, lo, hi);
                glm::vec3 extent = hi - lo;
                extent.y *= kLodVerticalWeight;
                diag = std::max(diag, glm::length(extent));
            }
        }
        lv.maxDiagonal = diag;
    }
    boundUnstoredDiagonals();
}

void LodQuadtree::boundUnstoredDiagonals() {
    if (m_firstStored == 0) {
        return;
    }
    // A bilinear cell's slope along x is at most the larger change along its two x edges (and
    // likewise along z), so over a square t cells wide its heights span at most t * (sx + sz).
    // The steepest cell bounds every node of a level that lies inside one cell.
    float steepest = 0.0f;
    const std::size_t n = std::size_t(m_lodGridX);
    for (std::size_t z = 0; z + 1 < std::size_t(m_lodGridZ); ++z) {
        const float* row0 = m_lodGrid.data() + z * n;
        const float* row1 = row0 + n;
        for (std::size_t x = 0; x + 1 < n; ++x) {
            const float sx =
                std::max(std::abs(row0[x + 1] - row0[x]), std::abs(row1[x + 1] - row1[x]));
            const float sz =
                std::max(std::abs(row1[x] - row0[x]), std::abs(row1[x + 1] - row0[x + 1]));
            steepest = std::max(steepest, sx + sz);
        }
    }
    for (int l = 0; l < m_firstStored; ++l) {
        const int size = nodeSize(l);
        const glm::vec3 extent(float(std::min(size, m_width - 1)) * m_spacing.x,
                               kLodVerticalWeight * steepest * float(size) / float(m_lodSpacing),
                               float(std::min(size, m_height - 1)) * m_spacing.y);
        m_levels[std::size_t(l)].maxDiagonal = glm::length(extent);
    }
}

std::size_t LodQuadtree::memoryBytes() const {
    std::size_t bytes = m_levels.capacity() * sizeof(Level) + m_lodGrid.capacity() * sizeof(float);
    for (const Level& l : m_levels) {
        bytes += (l.bounds.capacity() + l.lodBounds.capacity()) * sizeof(glm::vec2);
    }
    return bytes;
}

LodQuadtree::LodQuadtree(const Heightfield& field, const LodQuadtreeDesc& desc) {
    desc.validate();
    if (field.empty()) {
        throw Error(ErrorCode::InvalidValue, "LodQuadtree: the heightfield is empty");
    }
    initLevels(field.width(), field.height(), field.spacing(), field.origin(), desc);
    // Leaves: node (x, z) covers samples [x * P, x * P + P] (inclusive: border samples belong to
    // both neighbours, so a box contains every vertex of its patch). One pass over the rows; each
    // row's per-block min/max is merged into the one or two node rows that contain it.
    Level& leaves = m_levels[0];
    const int p = m_patchSize;
    std::vector<glm::vec2> rowBlocks(std::size_t(leaves.nodesX));
    for (int i = 0; i < m_height; ++i) {
        const float* row = field.heights().data() + std::size_t(i) * std::size_t(m_width);
        for (int bx = 0; bx < leaves.nodesX; ++bx) {
            const int j0 = bx * p;
            const int j1 = std::min(j0 + p, m_width - 1);
            float lo = row[j0];
            float hi = row[j0];
            for (int j = j0 + 1; j <= j1; ++j) {
                lo = std::min(lo, row[j]);
                hi = std::max(hi, row[j]);
            }
            rowBlocks[std::size_t(bx)] = {lo, hi};
        }
        auto merge = [&](int bz) {
            glm::vec2* dst = leaves.bounds.data() + std::size_t(bz) * std::size_t(leaves.nodesX);
            for (int bx = 0; bx < leaves.nodesX; ++bx) {
                dst[bx].x = std::min(dst[bx].x, rowBlocks[std::size_t(bx)].x);
                dst[bx].y = std::max(dst[bx].y, rowBlocks[std::size_t(bx)].y);
            }
        };
        const int bz = i / p;
        if (bz < leaves.nodesZ) {
            merge(bz);
        }
        if (i % p == 0 && i > 0) {
            merge(bz - 1);
        }
    }
    buildLodGrid(field);
    finishLevels();
}

LodQuadtree::LodQuadtree(int width, int height, glm::vec2 spacing, const Heightfield& coarse,
                         const LodQuadtreeDesc& desc) {
    desc.validate();
    if (coarse.empty() || width < 2 || height < 2) {
        throw Error(ErrorCode::InvalidValue, "LodQuadtree: the heightfield is empty");
    }
    // Boxes are stored from the first level whose nodes are at least a cell of the copy wide:
    // finer nodes would only repeat the same few coarse samples.
    const double toCoarseX = double(coarse.width() - 1) / double(width - 1);
    const double toCoarseZ = double(coarse.height() - 1) / double(height - 1);
    const double cell = 1.0 / std::min(toCoarseX, toCoarseZ); // field samples per coarse cell
    initLevels(width, height, spacing, coarse.origin(), desc, cell);
    // A node's box: the coarse samples over it and one beyond on each side, widened by half
    // their relief and a hundredth of the whole field's, for the detail the coarse copy leaves
    // out (a box too low would cull a patch still in view).
    const float global = 0.01f * (coarse.maxHeight() - coarse.minHeight());
    Level& stored = m_levels[std::size_t(m_firstStored)];
    const double size = double(nodeSize(m_firstStored));
    for (int z = 0; z < stored.nodesZ; ++z) {
        const int i0 = std::max(0, int(std::floor(double(z) * size * toCoarseZ)) - 1);
        const int i1 =
            std::min(coarse.height() - 1, int(std::ceil(double(z + 1) * size * toCoarseZ)) + 1);
        for (int x = 0; x < stored.nodesX; ++x) {
            const int j0 = std::max(0, int(std::floor(double(x) * size * toCoarseX)) - 1);
            const int j1 =
                std::min(coarse.width() - 1, int(std::ceil(double(x + 1) * size * toCoarseX)) + 1);
            float lo = std::numeric_limits<float>::max();
            float hi = std::numeric_limits<float>::lowest();
            for (int i = i0; i <= i1; ++i) {
                for (int j = j0; j <= j1; ++j) {
                    lo = std::min(lo, coarse.sample(i, j));
                    hi = std::max(hi, coarse.sample(i, j));
                }
            }
            const float margin = 0.5f * (hi - lo) + global;
            stored.bounds[std::size_t(z) * std::size_t(stored.nodesX) + std::size_t(x)] = {
                lo - margin, hi + margin};
        }
    }
    // The LOD distance heights: the coarse copy, bilinear, at the grid's points (four leaves
    // apart, as over a field, or a stored node's width when that is wider: a finer grid would
    // only interpolate the copy again).
    m_lodSpacing = std::max(m_patchSize * 4, nodeSize(m_firstStored));
    m_lodGridX = std::max((m_width - 1 + m_lodSpacing - 1) / m_lodSpacing + 1, 2);
    m_lodGridZ = std::max((m_height - 1 + m_lodSpacing - 1) / m_lodSpacing + 1, 2);
    m_lodGrid.resize(std::size_t(m_lodGridX) * std::size_t(m_lodGridZ));
    for (int z = 0; z < m_lodGridZ; ++z) {
        for (int x = 0; x < m_lodGridX; ++x) {
            const glm::vec2 at = worldXZ(float(std::min(x * m_lodSpacing, m_width - 1)),
                                         float(std::min(z * m_lodSpacing, m_height - 1)));
            m_lodGrid[std::size_t(z) * std::size_t(m_lodGridX) + std::size_t(x)] =
                coarse.heightAt(at.x, at.y);
        }
    }
    finishLevels();
}

void LodQuadtree::buildLodGrid(const Heightfield& field) {
    // Four leaf widths between points: fine enough to follow the terrain's shape, coarse enough
    // that levels 0-2 see its large-scale slope, not its sample-to-sample roughness. Each point
    // is the mean of the samples within half a spacing of it (a box filter: point samples of a
    // rough field would put that roughness back between the points).
    m_lodSpacing = m_patchSize * 4;
    const int half = m_lodSpacing / 2;
    m_lodGridX = std::max((m_width - 1 + m_lodSpacing - 1) / m_lodSpacing + 1, 2);
    m_lodGridZ = std::max((m_height - 1 + m_lodSpacing - 1) / m_lodSpacing + 1, 2);
    // Sums over half-spacing blocks: block b holds samples [b * half - half, b * half), so grid
    // point i gathers blocks 2i and 2i + 1 (samples [i * spacing - half, i * spacing + half)),
    // clipped to the field.
    const int blocksX = 2 * m_lodGridX;
    const int blocksZ = 2 * m_lodGridZ;
    std::vector<double> sum(std::size_t(blocksX) * std::size_t(blocksZ), 0.0);
    std::vector<int> count(sum.size(), 0);
    for (int i = 0; i < m_height; ++i) {
        const float* row = field.heights().data() + std::size_t(i) * std::size_t(m_width);
        const std::size_t bz = std::size_t((i + half) / half);
        for (int bx = 0; bx < blocksX; ++bx) {
            const int first = std::max(0, bx * half - half);
            const int last = std::min(m_width, bx * half); // exclusive
            float acc = 0.0f;
            for (int j = first; j < last; ++j) {
                acc += row[j];
            }
            const std::size_t k = bz * std::size_t(blocksX) + std::size_t(bx);
            sum[k] += double(acc);
            count[k] += std::max(0, last - first);
        }
    }
    m_lodGrid.resize(std::size_t(m_lodGridX) * std::size_t(m_lodGridZ));
    for (int z = 0; z < m_lodGridZ; ++z) {
        for (int x = 0; x < m_lodGridX; ++x) {
            double s = 0.0;
            int n = 0;
            for (int bz = 2 * z; bz <= 2 * z + 1; ++bz) {
                for (int bx = 2 * x; bx <= 2 * x + 1; ++bx) {
                    const std::size_t k = std::size_t(bz) * std::size_t(blocksX) + std::size_t(bx);
                    s += sum[k];
                    n += count[k];
                }
            }
            // The last point can lie more than half a spacing past the field's edge, its window
            // then empty: it repeats its neighbour, which keeps the last cell flat along that axis.
            float& v = m_lodGrid[std::size_t(z) * std::size_t(m_lodGridX) + std::size_t(x)];
            if (n > 0) {
                v = float(s / double(n));
            } else if (x * m_lodSpacing - half >= m_width) {
                v = m_lodGrid[std::size_t(z) * std::size_t(m_lodGridX) + std::size_t(x) - 1];
            } else {
                v = m_lodGrid[std::size_t(z - 1) * std::size_t(m_lodGridX) + std::size_t(x)];
            }
        }
    }
}

glm::vec2 LodQuadtree::lodRange(int x0, int z0, int size) const {
    // Vertices are clamped to the field, so the node's part of it is what counts. Bilinear
    // interpolation is linear along grid lines, so its extremes over a rectangle lie where the
    // rectangle's edges cross grid lines or at its corners: evaluate exactly those points.
    const int x1 = std::min(x0 + size, m_width - 1);
    const int z1 = std::min(z0 + size, m_height - 1);
    glm::vec2 range(std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest());
    auto next = [this](int v, int end) {
        const int grid = (v / m_lodSpacing + 1) * m_lodSpacing;
        return std::min(grid, end);
    };
    for (int z = z0;; z = next(z, z1)) {
        for (int x = x0;; x = next(x, x1)) {
            const float h = lodHeight(glm::vec2(float(x), float(z)));
            range.x = std::min(range.x, h);
            range.y = std::max(range.y, h);
            if (x >= x1) {
                break;
            }
        }
        if (z >= z1) {
            break;
        }
    }
    return range;
}

void LodQuadtree::box(int x0, int z0, int size, glm::vec2 heights, glm::vec3& lo,
                      glm::vec3& hi) const {
    const glm::vec2 a = worldXZ(float(x0), float(z0));
    const glm::vec2 b =
        worldXZ(float(std::min(x0 + size, m_width - 1)), float(std::min(z0 + size, m_height - 1)));
    lo = {a.x, heights.x, a.y};
    hi = {b.x, heights.y, b.y};
}

int LodQuadtree::uniformLevel(const LodSettings& settings, const LodScreen& screen) const {
    // Vertex spacing of level L on screen: 2^L * spacing * pixelsPerUnit (the wider of the two
    // spacings, so neither axis is coarser than asked).
    const float finest = std::max(m_spacing.x, m_spacing.y) * screen.pixelsPerUnit;
    int level = 0;
    while (level < levels() - 1 && finest * float(1 << level) < settings.vertexSpacingPixels) {
        ++level;
    }
    return level;
}

void LodQuadtree::ranges(const LodSettings& settings, std::vector<float>& range,
                         std::vector<glm::vec2>& morph, const LodScreen& screen) const {
    settings.validate();
    const int n = levels();
    range.resize(std::size_t(n));
    morph.resize(std::size_t(n));
    constexpr float kUnbounded = std::numeric_limits<float>::max();
    const bool screenKnown = settings.finestRange == 0.0f && screen.pixelsPerUnit > 0.0f &&
                             std::isfinite(screen.pixelsPerUnit);
    if (screenKnown && screen.orthographic) {
        // Distance does not change the projected size: one level everywhere, nothing to morph.
        // Range 0 below it marks levels select() never splits into.
        const int uniform = uniformLevel(settings, screen);
        for (int l = 0; l < n; ++l) {
            range[std::size_t(l)] = l < uniform ? 0.0f : kUnbounded;
            morph[std::size_t(l)] = {kUnbounded, kUnbounded};
        }
        return;
    }
    const float f = settings.morphFraction;
    const float spacing = std::max(m_spacing.x, m_spacing.y);
    const float leaf = float(m_patchSize) * spacing;
    float r = settings.finestRange > 0.0f ? settings.finestRange
              : screenKnown
                  // Level 0's vertices (spacing apart) reach vertexSpacingPixels at r.
                  ? spacing * screen.pixelsPerUnit / settings.vertexSpacingPixels
                  : LodSettings::kDefaultFinestRangeInLeaves * leaf;
    float previous = 0.0f;
    for (int l = 0; l < n; ++l) {
        if (l == n - 1) {
            range[std::size_t(l)] = kUnbounded;
            morph[std::size_t(l)] = {kUnbounded, kUnbounded};
            break;
        }
        range[std::size_t(l)] = r;
        const float start = r - f * (r - previous);
        morph[std::size_t(l)] = {start, start + 0.99f * (r - start)};
        previous = r;
        // The no-crack condition of the header comment, with 0.1% to spare for rounding.
        r = std::max(2.0f * r, r + 1.001f * maxDiagonal(l) / (1.0f - f));
    }
}

struct LodQuadtree::Context {
    Frustum frustum;
    glm::vec3 eye;
    bool cull;
    std::array<float, LodQuadtreeDesc::kMaxLevels + 1> rangeSq;
    LodSelection* out;
};

namespace {

// The LOD distance (see LodQuadtree.hpp): vertical offsets weigh kLodVerticalWeight.
float distanceSq(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& p) {
    glm::vec3 d = glm::max(glm::max(lo - p, p - hi), glm::vec3(0.0f));
    d.y *= LodQuadtree::kLodVerticalWeight;
    return glm::dot(d, d);
}

} // namespace

void LodQuadtree::addPatch(Context& ctx, int level, int x0, int z0, int quads, glm::vec2 heights,
                           std::vector<LodPatch>& to) const {
    const int step = 1 << level;
    const glm::vec2 morph = ctx.out->levelMorph[std::size_t(level)];
    to.push_back({.origin = {x0, z0},
                  .level = level,
                  .step = step,
                  .quads = quads,
                  .worldOrigin = worldXZ(float(x0), float(z0)),
                  .worldSize = float(quads * step) * m_spacing,
                  .morphStart = morph.x,
                  .morphEnd = morph.y,
                  .minHeight = heights.x,
                  .maxHeight = heights.y});
}

bool LodQuadtree::selectNode(Context& ctx, int level, int x, int z, bool parentInside) const {
    const glm::vec2 heights = nodeHeights(level, x, z);
    const int size = nodeSize(level);
    const int x0 = x * size;
    const int z0 = z * size;
    glm::vec3 lo;
    glm::vec3 hi;
    box(x0, z0, size, nodeLodHeights(level, x, z), lo, hi);
    const float dSq = distanceSq(lo, hi, ctx.eye);
    box(x0, z0, size, heights, lo, hi); // the true extent, for culling
    if (dSq > ctx.rangeSq[std::size_t(level)]) {
        return false; // the parent draws this area at its own level
    }
    bool inside = parentInside || !ctx.cull;
    if (!inside) {
        const Frustum::Containment c = ctx.frustum.classify(lo, hi);
        if (c == Frustum::Containment::Outside) {
            addPatch(ctx, level, x0, z0, m_patchSize, heights, ctx.out->culled);
            return true;
        }
        inside = c == Frustum::Containment::Inside;
    }
    if (level == 0) {
        addPatch(ctx, 0, x0, z0, m_patchSize, heights, ctx.out->patches);
        return true;
    }
    const Level& cl = m_levels[std::size_t(level) - 1];
    const bool split = dSq <= ctx.rangeSq[std::size_t(level) - 1];
    const bool complete = 2 * x + 1 < cl.nodesX && 2 * z + 1 < cl.nodesZ;
    if (!split && complete) {
        addPatch(ctx, level, x0, z0, m_patchSize, heights, ctx.out->patches);
        return true;
    }
    // Children nearest the eye first, so the patch list is roughly front to back.
    const int half = size / 2;
    const glm::vec2 centre = worldXZ(float(x0 + half), float(z0 + half));
    const int fx = ctx.eye.x > centre.x ? 1 : 0;
    const int fz = ctx.eye.z > centre.y ? 1 : 0;
    const int order[4][2] = {{fx, fz}, {1 - fx, fz}, {fx, 1 - fz}, {1 - fx, 1 - fz}};
    for (const auto& o : order) {
        const int cx = 2 * x + o[0];
        const int cz = 2 * z + o[1];
        if (cx >= cl.nodesX || cz >= cl.nodesZ) {
            continue; // entirely beyond the field's last sample
        }
        if (split && selectNode(ctx, level - 1, cx, cz, inside)) {
            continue;
        }
        // This quarter is outside range(level - 1): draw it at this level.
        const glm::vec2 ch = nodeHeights(level - 1, cx, cz);
        const int qx = x0 + o[0] * half;
        const int qz = z0 + o[1] * half;
        if (!inside) {
            glm::vec3 qlo;
            glm::vec3 qhi;
            box(qx, qz, half, ch, qlo, qhi);
            if (ctx.frustum.classify(qlo, qhi) == Frustum::Containment::Outside) {
                addPatch(ctx, level, qx, qz, m_patchSize / 2, ch, ctx.out->culled);
                continue;
            }
        }
        addPatch(ctx, level, qx, qz, m_patchSize / 2, ch, ctx.out->patches);
    }
    return true;
}

void LodQuadtree::select(const glm::mat4& viewProjection, const glm::vec3& eye,
                         const LodSettings& settings, LodSelection& out,
                         const LodScreen& screen) const {
    out.clear();
    ranges(settings, out.levelRange, out.levelMorph, screen);
    Context ctx{.frustum = Frustum(viewProjection),
                .eye = eye,
                .cull = settings.frustumCull,
                .rangeSq = {},
                .out = &out};
    for (int l = 0; l < levels(); ++l) {
        const float r = out.levelRange[std::size_t(l)];
        // A range of 0 (below an orthographic view's uniform level) is never split into, not
        // even by an eye inside the node's box.
        ctx.rangeSq[std::size_t(l)] = l == levels() - 1 ? std::numeric_limits<float>::infinity()
                                      : r > 0.0f        ? r * r
                                                        : -1.0f;
    }
    selectNode(ctx, levels() - 1, 0, 0, false);
}

} // namespace terrain
