#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/TerrainMesh.hpp>

#include "core/HugePages.hpp"
#include "core/MeshKernels.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <thread>
#include <vector>

namespace terrain {

void TerrainMeshDesc::validate() const {
    auto check = [](bool ok, const char* field, const std::string& what) {
        if (!ok) {
            throw Error(ErrorCode::InvalidValue,
                        std::string("TerrainMeshDesc.") + field + ": " + what);
        }
    };
    check(firstRow >= 0, "firstRow", std::to_string(firstRow) + " must not be negative");
    check(firstColumn >= 0, "firstColumn", std::to_string(firstColumn) + " must not be negative");
    check(rows == 0 || rows >= 2, "rows",
          std::to_string(rows) + " is invalid; use at least 2 sample rows, or 0 for the rest");
    check(columns == 0 || columns >= 2, "columns",
          std::to_string(columns) +
              " is invalid; use at least 2 sample columns, or 0 for the rest");
    check(threads >= 0, "threads", "must be 0 (automatic) or a positive count");
}

TerrainMesh::TerrainMesh(const Heightfield& field, const TerrainMeshDesc& desc) {
    rebuild(field, desc);
}

void TerrainMesh::rebuild(const Heightfield& field, const TerrainMeshDesc& desc) {
    desc.validate();
    if (field.empty()) {
        throw Error(ErrorCode::InvalidValue, "TerrainMesh: the heightfield is empty");
    }
    const int rows = desc.rows == 0 ? field.height() - desc.firstRow : desc.rows;
    const int columns = desc.columns == 0 ? field.width() - desc.firstColumn : desc.columns;
    auto outside = [&](const char* what) {
        throw Error(ErrorCode::InvalidValue,
                    std::string("TerrainMeshDesc: region rows ") + std::to_string(desc.firstRow) +
                        "+" + std::to_string(rows) + ", columns " +
                        std::to_string(desc.firstColumn) + "+" + std::to_string(columns) + " " +
                        what + " of the " + std::to_string(field.width()) + "x" +
                        std::to_string(field.height()) + " heightfield");
    };
    if (rows < 2 || columns < 2 || static_cast<long long>(desc.firstRow) + rows > field.height() ||
        static_cast<long long>(desc.firstColumn) + columns > field.width()) {
        outside("is not a rectangle of at least 2x2 samples inside");
    }
    const std::size_t vertexCount = std::size_t(rows) * std::size_t(columns);
    if (vertexCount > std::numeric_limits<std::uint32_t>::max()) {
        outside("has more vertices than uint32 indices address; split it into regions");
    }
    const std::size_t indexCount = std::size_t(rows - 1) * std::size_t(columns - 1) * 6;

    // Storage is default-initialised (not zero-filled): every element is written below, the
    // first time on huge pages (a 4097^2 mesh is 0.9 GB: 230k faults of 4 KiB pages otherwise).
    if (vertexCount > m_vertexCapacity) {
        m_vertices = std::make_unique_for_overwrite<TerrainVertex[]>(vertexCount);
        detail::adviseHugePages(m_vertices.get(), vertexCount * sizeof(TerrainVertex));
        m_vertexCapacity = vertexCount;
    }
    if (indexCount > m_indexCapacity) {
        m_indices = std::make_unique_for_overwrite<std::uint32_t[]>(indexCount);
        detail::adviseHugePages(m_indices.get(), indexCount * sizeof(std::uint32_t));
        m_indexCapacity = indexCount;
    }
    m_rows = rows;
    m_columns = columns;
    m_firstRow = desc.firstRow;
    m_firstColumn = desc.firstColumn;

    std::vector<float> xs(static_cast<std::size_t>(columns));
    std::vector<float> us(static_cast<std::size_t>(columns));
    for (int c = 0; c < columns; ++c) {
        const int j = desc.firstColumn + c;
        xs[std::size_t(c)] = field.origin().x + float(j) * field.spacing().x;
        us[std::size_t(c)] = float(j) / float(field.width() - 1);
    }
    const detail::GridRegion region{desc.firstRow, desc.firstColumn, rows, columns};
    const detail::ColumnTables tables{xs.data(), us.data()};

    int threads = desc.threads;
    if (threads == 0) {
        threads = static_cast<long long>(vertexCount) >= TerrainMeshDesc::kParallelVertices
                      ? int(std::max(1u, std::thread::hardware_concurrency()))
                      : 1;
    }
    threads = std::clamp(threads, 1, rows - 1);
    TerrainVertex* vertices = m_vertices.get();
    std::uint32_t* indices = m_indices.get();
    const std::size_t indicesPerQuadRow = std::size_t(columns - 1) * 6;
    // Each thread owns a band of rows: its vertices and the quads whose top row is in the band,
    // so the bands write disjoint memory and no thread waits for another.
    auto band = [&](int t) {
        const int r0 = (rows - 1) * t / threads;
        const int r1 = (rows - 1) * (t + 1) / threads;
        detail::writeVertexRows(field, region, tables, r0, t == threads - 1 ? rows : r1, vertices);
        detail::writeIndexRows(columns, r0, r1, indices + std::size_t(r0) * indicesPerQuadRow);
    };
    {
        std::vector<std::jthread> workers;
        workers.reserve(std::size_t(threads - 1));
        for (int t = 1; t < threads; ++t) {
            workers.emplace_back(band, t);
        }
        band(0);
    }
    m_indexCount = indexCount;
    m_georeference = field.georeference();
    m_holes.clear();
    m_holeCount = 0;
    if (field.holeCount() > 0) {
        dropHoles(field);
    }
}

void TerrainMesh::dropHoles(const Heightfield& field) {
    m_holes.assign(vertexCount(), 0);
    for (int r = 0; r < m_rows; ++r) {
        for (int c = 0; c < m_columns; ++c) {
            const bool hole = field.isHole(m_firstRow + r, m_firstColumn + c);
            m_holes[std::size_t(r) * std::size_t(m_columns) + std::size_t(c)] = hole ? 1 : 0;
            m_holeCount += hole ? 1 : 0;
        }
    }
    if (m_holeCount == 0) {
        m_holes.clear();
        return;
    }
    // Keep the quads without a hole corner, in order (the full grid's order minus the holes).
    std::uint32_t* out = m_indices.get();
    const std::uint32_t* in = m_indices.get();
    for (int r = 0; r + 1 < m_rows; ++r) {
        for (int c = 0; c + 1 < m_columns; ++c, in += 6) {
            if (!(isHole(r, c) || isHole(r, c + 1) || isHole(r + 1, c) || isHole(r + 1, c + 1))) {
                std::copy(in, in + 6, out);
                out += 6;
            }
        }
    }
    m_indexCount = std::size_t(out - m_indices.get());
}

} // namespace terrain
