#include "export/GltfGeometry.hpp"

#include "export/GltfMeshopt.hpp"

#include <terrain/Error.hpp>
#include <terrain/GerstnerGrid.hpp>
#include <terrain/GerstnerGridOutput.hpp>

#include <glm/common.hpp>
#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

namespace terrain::detail {
namespace {

std::vector<int> lodAxis(int count, int step) {
    std::vector<int> axis;
    for (int i = 0; i < count - 1; i += step) {
        axis.push_back(i);
    }
    axis.push_back(count - 1);
    return axis;
}

// Grid indices of a rows x columns vertex block, skipping the cells `hole(r, c)` names.
template <typename Index, typename Hole>
Index* writeGridIndices(int rows, int columns, Index* out, Hole&& hole) {
    for (int r = 0; r + 1 < rows; ++r) {
        for (int c = 0; c + 1 < columns; ++c) {
            if (hole(r, c)) {
                continue;
            }
            const auto a = Index(r * columns + c);
            const auto b = Index(a + 1);
            const auto cc = Index(a + columns);
            const auto d = Index(cc + 1);
            // (a, c, b), (b, c, d): counter-clockwise seen from +Y, as TerrainMesh and Water.
            *out++ = a;
            *out++ = cc;
            *out++ = b;
            *out++ = b;
            *out++ = cc;
            *out++ = d;
        }
    }
    return out;
}

template <typename Index>
void writeGridIndices(int rows, int columns, Index* out) {
    writeGridIndices(rows, columns, out, [](int, int) { return false; });
}

// Cells of a chunk that are not holes.
std::size_t solidCells(const GltfGrid& grid, const GltfChunk& chunk) {
    std::size_t cells = 0;
    for (int r = chunk.firstRow; r < chunk.lastRow; ++r) {
        for (int c = chunk.firstColumn; c < chunk.lastColumn; ++c) {
            cells += grid.cellIsHole(r, c) ? 0 : 1;
        }
    }
    return cells;
}

void floatBounds(const TerrainVertex* v, std::size_t count, std::array<double, 3>& lo,
                 std::array<double, 3>& hi) {
    glm::vec3 mn(std::numeric_limits<float>::max());
    glm::vec3 mx(-std::numeric_limits<float>::max());
    for (std::size_t i = 0; i < count; ++i) {
        mn = glm::min(mn, v[i].position);
        mx = glm::max(mx, v[i].position);
    }
    for (int k = 0; k < 3; ++k) {
        lo[std::size_t(k)] = double(mn[k]);
        hi[std::size_t(k)] = double(mx[k]);
    }
}

// Rounds half away from zero without lround's library call (hot: 17 M vertices a run).
std::int16_t quantizeCoordinate(float p, float centre, float inv) {
    const float x = std::clamp((p - centre) * inv, -32767.0f, 32767.0f);
    return std::int16_t(x >= 0.0f ? int(x + 0.5f) : int(x - 0.5f));
}

// The chunk's quantization from its float bounds: one scale for all axes (normals stay valid
// without correction for a non-uniform scale) around the centre. Quantizing is monotonic in
// each coordinate, so the stored int16 bounds are the quantized float bounds.
void setQuantization(GltfChunk& chunk) {
    const glm::vec3 mn(float(chunk.min[0]), float(chunk.min[1]), float(chunk.min[2]));
    const glm::vec3 mx(float(chunk.max[0]), float(chunk.max[1]), float(chunk.max[2]));
    const glm::vec3 centre = (mn + mx) * 0.5f;
    const glm::vec3 half = (mx - mn) * 0.5f;
    float scale = std::max({half.x, half.y, half.z});
    if (!(scale > 0.0f)) {
        scale = 1.0f;
    }
    // A hair of headroom so rounding of (p - centre) / scale never leaves [-1, 1].
    scale *= 1.0f + 1e-6f;
    chunk.translation = centre;
    chunk.scale = scale;
    const float inv = 32767.0f / scale;
    for (int k = 0; k < 3; ++k) {
        chunk.min[std::size_t(k)] = quantizeCoordinate(mn[k], centre[k], inv);
        chunk.max[std::size_t(k)] = quantizeCoordinate(mx[k], centre[k], inv);
    }
}

void quantizeVertices(const TerrainVertex* v, std::size_t n, const GltfChunk& chunk,
                      std::vector<std::uint8_t>& out) {
    out.resize(n * kQuantizedStride);
    const float inv = 32767.0f / chunk.scale;
    for (std::size_t i = 0; i < n; ++i) {
        std::uint8_t* o = out.data() + i * kQuantizedStride;
        std::int16_t q[4];
        for (int k = 0; k < 3; ++k) {
            q[k] = quantizeCoordinate(v[i].position[k], chunk.translation[k], inv);
        }
        q[3] = 0; // padding: every element is 4-byte aligned
        std::memcpy(o, q, 8);
        const auto nq = quantizeNormal(v[i].normal);
        const std::int8_t normal[4] = {nq[0], nq[1], nq[2], 0};
        std::memcpy(o + 8, normal, 4);
        std::uint16_t uv[2];
        for (int k = 0; k < 2; ++k) {
            uv[k] = std::uint16_t(int(std::clamp(v[i].uv[k], 0.0f, 1.0f) * 65535.0f + 0.5f));
        }
        std::memcpy(o + 12, uv, 4);
    }
}

bool simplifies(const GltfChunkOptions& options) {
    return options.maxError > 0.0f || options.triangleRatio > 0.0;
}

} // namespace

std::array<std::int8_t, 3> quantizeNormal(const glm::vec3& n) {
    std::array<std::int8_t, 3> best{0, 127, 0};
    float bestError = std::numeric_limits<float>::max();
    const glm::vec3 s = n * 127.0f;
    const glm::vec3 f = glm::floor(s);
    for (int mask = 0; mask < 8; ++mask) {
        glm::vec3 q = f;
        for (int k = 0; k < 3; ++k) {
            q[k] = std::clamp(q[k] + float((mask >> k) & 1), -127.0f, 127.0f);
        }
        // Length first (|q|^2 - 127^2 orders the candidates as |q| - 127 does, without a sqrt),
        // direction second.
        const glm::vec3 d = q - s;
        const float error = std::abs(q.x * q.x + q.y * q.y + q.z * q.z - 16129.0f) * 4.0f +
                            (d.x * d.x + d.y * d.y + d.z * d.z);
        if (error < bestError) {
            bestError = error;
            best = {std::int8_t(q.x), std::int8_t(q.y), std::int8_t(q.z)};
        }
    }
    return best;
}

GltfGrid makeGltfGrid(const TerrainMesh& mesh, int lodLevel) {
    if (mesh.rows() < 2 || mesh.columns() < 2) {
        throw Error(ErrorCode::InvalidValue, "glTF export: the terrain mesh is empty");
    }
    const int step = 1 << lodLevel;
    GltfGrid grid{&mesh, lodAxis(mesh.rows(), step), lodAxis(mesh.columns(), step), {}};
    if (mesh.holeCount() == 0) {
        return grid;
    }
    // A coarse cell is a hole when any mesh sample it spans is one, so no exported triangle
    // covers a hole at any LOD level.
    const std::size_t gridColumns = grid.columns.size() - 1;
    grid.cellHoles.assign((grid.rows.size() - 1) * gridColumns, 0);
    for (std::size_t r = 0; r + 1 < grid.rows.size(); ++r) {
        for (std::size_t c = 0; c < gridColumns; ++c) {
            bool hole = false;
            for (int i = grid.rows[r]; i <= grid.rows[r + 1] && !hole; ++i) {
                for (int j = grid.columns[c]; j <= grid.columns[c + 1] && !hole; ++j) {
                    hole = mesh.isHole(i, j);
                }
            }
            grid.cellHoles[r * gridColumns + c] = hole ? 1 : 0;
        }
    }
    return grid;
}

std::vector<GltfChunk> planGltfChunks(const GltfGrid& grid) {
    std::vector<GltfChunk> chunks;
    const int rows = int(grid.rows.size());
    const int columns = int(grid.columns.size());
    for (int r = 0; r < rows - 1; r += kGltfChunkQuads) {
        for (int c = 0; c < columns - 1; c += kGltfChunkQuads) {
            GltfChunk chunk;
            chunk.firstRow = r;
            chunk.lastRow = std::min(r + kGltfChunkQuads, rows - 1);
            chunk.firstColumn = c;
            chunk.lastColumn = std::min(c + kGltfChunkQuads, columns - 1);
            chunks.push_back(std::move(chunk));
        }
    }
    return chunks;
}

bool gltfChunksMeasurable(const GltfChunkOptions& options) {
    return !simplifies(options) && !options.compress;
}

void measureGltfChunk(const GltfGrid& grid, const GltfChunkOptions& options, GltfChunk& chunk) {
    const TerrainMesh& mesh = *grid.mesh;
    const std::span<const TerrainVertex> source = mesh.vertices();
    const std::size_t meshColumns = std::size_t(mesh.columns());
    const int rows = chunk.lastRow - chunk.firstRow + 1;
    const int columns = chunk.lastColumn - chunk.firstColumn + 1;
    // The bounds of exactly the positions buildGltfChunk copies (it does not move vertices).
    glm::vec3 mn(std::numeric_limits<float>::max());
    glm::vec3 mx(-std::numeric_limits<float>::max());
    for (int r = 0; r < rows; ++r) {
        const TerrainVertex* row =
            source.data() + std::size_t(grid.rows[std::size_t(chunk.firstRow + r)]) * meshColumns;
        for (int c = 0; c < columns; ++c) {
            const glm::vec3& p = row[grid.columns[std::size_t(chunk.firstColumn + c)]].position;
            mn = glm::min(mn, p);
            mx = glm::max(mx, p);
        }
    }
    for (int k = 0; k < 3; ++k) {
        chunk.min[std::size_t(k)] = double(mn[k]);
        chunk.max[std::size_t(k)] = double(mx[k]);
    }
    chunk.vertexCount = std::size_t(rows) * std::size_t(columns);
    chunk.indexCount = solidCells(grid, chunk) * 6;
    if (options.quantize) {
        setQuantization(chunk);
    }
    chunk.measured = true;
}

void buildGltfChunk(const GltfGrid& grid, const GltfChunkOptions& options, GltfChunk& chunk,
                    GltfChunkBytes& out) {
    const TerrainMesh& mesh = *grid.mesh;
    const std::span<const TerrainVertex> source = mesh.vertices();
    const int rows = chunk.lastRow - chunk.firstRow + 1;
    const int columns = chunk.lastColumn - chunk.firstColumn + 1;
    std::size_t n = std::size_t(rows) * std::size_t(columns);
    // Quantizing reads the float vertices from `floats`; otherwise they are the output.
    std::vector<std::uint8_t>& floats = options.quantize ? out.floats : out.vertices;
    floats.resize(n * kFloatStride);
    auto* v = reinterpret_cast<TerrainVertex*>(floats.data());
    const std::size_t meshColumns = std::size_t(mesh.columns());
    const float uScale =
        options.uv.baked ? float(options.uv.textureWidth - 1) / float(mesh.columns() - 1) : 0.0f;
    const float vScale =
        options.uv.baked ? float(options.uv.textureHeight - 1) / float(mesh.rows() - 1) : 0.0f;
    for (int r = 0; r < rows; ++r) {
        const int meshRow = grid.rows[std::size_t(chunk.firstRow + r)];
        const TerrainVertex* row = source.data() + std::size_t(meshRow) * meshColumns;
        TerrainVertex* o = v + std::size_t(r) * std::size_t(columns);
        for (int c = 0; c < columns; ++c) {
            const int meshColumn = grid.columns[std::size_t(chunk.firstColumn + c)];
            o[c] = row[meshColumn];
            if (options.uv.baked) {
                // The centre of the texel baked from this very vertex.
                o[c].uv = {(0.5f + float(meshColumn) * uScale) / float(options.uv.textureWidth),
                           (0.5f + float(meshRow) * vScale) / float(options.uv.textureHeight)};
            }
        }
    }
    std::size_t indexCount = solidCells(grid, chunk) * 6;
    auto hole = [&](int r, int c) {
        return grid.cellIsHole(chunk.firstRow + r, chunk.firstColumn + c);
    };
    if (!simplifies(options)) {
        out.indices.resize(indexCount * sizeof(std::uint16_t));
        writeGridIndices(rows, columns, reinterpret_cast<std::uint16_t*>(out.indices.data()), hole);
    } else {
        std::vector<unsigned int> indices(indexCount);
        // Locked borders (below) include the holes' edges, which stay as sharp as the source.
        writeGridIndices(rows, columns, indices.data(), hole);
        const float* positions = &v[0].position.x;
        const float extent = meshopt_simplifyScale(positions, n, kFloatStride);
        const float relativeError =
            options.maxError > 0.0f && extent > 0.0f ? options.maxError / extent : 1e3f;
        std::size_t target = 0;
        if (options.triangleRatio > 0.0) {
            target = std::size_t(double(indexCount / 3) * options.triangleRatio) * 3;
        }
        std::vector<unsigned int> simplified(indices.size());
        float resultError = 0.0f;
        // Locked borders keep every chunk edge identical to its neighbour's: no cracks.
        const std::size_t count = meshopt_simplify(
            simplified.data(), indices.data(), indices.size(), positions, n, kFloatStride, target,
            relativeError, meshopt_SimplifyLockBorder, &resultError);
        simplified.resize(count);
        chunk.simplificationError = resultError * extent;
        // Drop the vertices no triangle uses; first-use order also suits the vertex fetch.
        std::vector<TerrainVertex> compact(n);
        n = meshopt_optimizeVertexFetch(compact.data(), simplified.data(), simplified.size(), v, n,
                                        sizeof(TerrainVertex));
        floats.resize(n * kFloatStride);
        std::memcpy(floats.data(), compact.data(), n * kFloatStride);
        v = reinterpret_cast<TerrainVertex*>(floats.data());
        indexCount = simplified.size();
        out.indices.resize(indexCount * sizeof(std::uint16_t));
        auto* index16 = reinterpret_cast<std::uint16_t*>(out.indices.data());
        for (std::size_t i = 0; i < simplified.size(); ++i) {
            index16[i] = std::uint16_t(simplified[i]);
        }
    }
    if (!chunk.measured) {
        chunk.vertexCount = n;
        chunk.indexCount = indexCount;
        floatBounds(v, n, chunk.min, chunk.max);
        if (options.quantize) {
            setQuantization(chunk);
        }
    }
    if (options.quantize) {
        quantizeVertices(v, n, chunk, out.vertices);
    }
    if (options.compress) {
        const std::size_t stride = options.quantize ? kQuantizedStride : kFloatStride;
        encodeMeshoptVertices(out.vertices, n, stride, out.encoded);
        std::swap(out.vertices, out.encoded);
        encodeMeshoptTriangles(out.indices, indexCount, 2, n, out.encoded, out.indices32);
        std::swap(out.indices, out.encoded);
    }
}

GltfWaterMesh buildGltfWater(const WaterDesc& water, double time) {
    // The grid Water draws: (grid + 1)^2 vertices over [-scale, scale]^2 at the water level.
    const GerstnerGrid grid{.gridSize = water.grid,
                            .extent = 2.0f * water.horizontalScale,
                            .centre = {0.0f, 0.0f},
                            .level = water.level};
    const std::size_t n = grid.vertexCount();
    std::vector<float> soa(n * 6);
    const GerstnerGridOutput output{.x = {soa.data(), n},
                                    .y = {soa.data() + n, n},
                                    .z = {soa.data() + 2 * n, n},
                                    .nx = {soa.data() + 3 * n, n},
                                    .ny = {soa.data() + 4 * n, n},
                                    .nz = {soa.data() + 5 * n, n}};
    water.waves.evaluateGrid(grid, time, output);
    GltfWaterMesh mesh;
    mesh.vertexCount = n;
    mesh.vertexBytes.resize(n * kFloatStride);
    auto* v = reinterpret_cast<TerrainVertex*>(mesh.vertexBytes.data());
    const int side = grid.verticesPerSide();
    // water.vert: uv = (rest / extent + 0.5) * repeat + scroll, scroll = fract(speed * t).
    const float scroll = float(std::fmod(double(water.speed) * time, 1.0));
    for (int j = 0; j < side; ++j) {
        for (int i = 0; i < side; ++i) {
            const std::size_t k = std::size_t(j) * std::size_t(side) + std::size_t(i);
            const float restX =
                -water.horizontalScale + grid.extent * float(i) / float(grid.gridSize);
            const float restZ =
                -water.horizontalScale + grid.extent * float(j) / float(grid.gridSize);
            v[k].position = {soa[k], soa[n + k], soa[2 * n + k]};
            v[k].normal = {soa[3 * n + k], soa[4 * n + k], soa[5 * n + k]};
            v[k].uv = {(restX / grid.extent + 0.5f) * water.textureRepeat + scroll,
                       (restZ / grid.extent + 0.5f) * water.textureRepeat + scroll};
        }
    }
    floatBounds(v, n, mesh.min, mesh.max);
    mesh.indexCount = std::size_t(grid.gridSize) * std::size_t(grid.gridSize) * 6;
    mesh.wideIndices = n > 65535;
    if (mesh.wideIndices) {
        mesh.indexBytes.resize(mesh.indexCount * 4);
        writeGridIndices(side, side, reinterpret_cast<std::uint32_t*>(mesh.indexBytes.data()));
    } else {
        mesh.indexBytes.resize(mesh.indexCount * 2);
        writeGridIndices(side, side, reinterpret_cast<std::uint16_t*>(mesh.indexBytes.data()));
    }
    return mesh;
}

} // namespace terrain::detail
