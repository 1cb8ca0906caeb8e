#pragma once

#include <terrain/TerrainMeshDesc.hpp>
#include <terrain/TerrainVertex.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

namespace terrain {

class Heightfield;

// An indexed triangle grid over a Heightfield or a rectangle of it.
//
// Vertex (r, c) of the region is sample (firstRow + r, firstColumn + c) and lies at
// vertices()[r * columns() + c]: position and uv by the Heightfield's world mapping, normal by
// central differences of the heights (one-sided at the field's border). Normals of a region use
// its neighbours outside the region, so meshes of adjacent regions shade seamlessly.
//
// Indices are uint32 (a region is limited to 2^32 vertices), 6 per quad, two triangles
// (a, c, b) and (b, c, d) for a = (r, c), b = (r, c+1), c = (r+1, c), d = (r+1, c+1): counter-
// clockwise seen from +Y (GL's default front face).
//
// Move-only: a 4097^2 mesh is about 1 GB and should not be copied by accident.
class TerrainMesh {
public:
    TerrainMesh() = default;
    // Builds the mesh; throws Error when the desc or region is invalid for the field.
    explicit TerrainMesh(const Heightfield& field, const TerrainMeshDesc& desc = {});

    TerrainMesh(TerrainMesh&&) noexcept = default;
    TerrainMesh& operator=(TerrainMesh&&) noexcept = default;
    TerrainMesh(const TerrainMesh&) = delete;
    TerrainMesh& operator=(const TerrainMesh&) = delete;

    // Rebuilds in place, reusing the storage when it is large enough (no allocation, no page
    // faults); for edited heights or a moving region. Throws like the constructor.
    void rebuild(const Heightfield& field, const TerrainMeshDesc& desc = {});

    // Sample rows and columns of the region (0 when empty).
    int rows() const { return m_rows; }
    int columns() const { return m_columns; }
    // First sample row and column of the region in the field.
    int firstRow() const { return m_firstRow; }
    int firstColumn() const { return m_firstColumn; }

    std::span<const TerrainVertex> vertices() const { return {m_vertices.get(), vertexCount()}; }
    std::span<const std::uint32_t> indices() const { return {m_indices.get(), indexCount()}; }
    std::size_t vertexCount() const { return std::size_t(m_rows) * std::size_t(m_columns); }
    std::size_t indexCount() const {
        return m_rows < 2 ? 0 : std::size_t(m_rows - 1) * std::size_t(m_columns - 1) * 6;
    }
    std::size_t triangleCount() const { return indexCount() / 3; }
    // Bytes of vertex and index data (what a GL upload copies).
    std::size_t sizeInBytes() const {
        return vertexCount() * sizeof(TerrainVertex) + indexCount() * sizeof(std::uint32_t);
    }

private:
    int m_rows = 0;
    int m_columns = 0;
    int m_firstRow = 0;
    int m_firstColumn = 0;
    std::size_t m_vertexCapacity = 0;
    std::size_t m_indexCapacity = 0;
    std::unique_ptr<TerrainVertex[]> m_vertices;
    std::unique_ptr<std::uint32_t[]> m_indices;
};

} // namespace terrain
