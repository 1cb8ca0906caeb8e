#pragma once

#include <terrain/Georeference.hpp>
#include <terrain/TerrainMeshDesc.hpp>
#include <terrain/TerrainVertex.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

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
// clockwise seen from +Y (GL's default front face). A quad with a hole at any corner has no
// triangles (its vertices stay, at the field's filled heights, so the grid stays regular).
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
    std::size_t indexCount() const { return m_indexCount; }
    std::size_t triangleCount() const { return indexCount() / 3; }
    // Bytes of vertex and index data (what a GL upload copies).
    std::size_t sizeInBytes() const {
        return vertexCount() * sizeof(TerrainVertex) + indexCount() * sizeof(std::uint32_t);
    }

    // Hole samples inside the region, and one byte per region vertex (row-major), 1 at a hole;
    // empty when the region has none.
    std::size_t holeCount() const { return m_holeCount; }
    std::span<const std::uint8_t> holeMask() const { return m_holes; }
    bool isHole(int r, int c) const {
        return !m_holes.empty() && m_holes[std::size_t(r) * std::size_t(m_columns) + c] != 0;
    }
    // Where the field sits on the Earth, when it was georeferenced (Heightfield::georeference).
    const std::optional<Georeference>& georeference() const { return m_georeference; }

private:
    void dropHoles(const Heightfield& field);

    std::size_t m_indexCount = 0;
    std::size_t m_holeCount = 0;
    std::vector<std::uint8_t> m_holes;
    std::optional<Georeference> m_georeference;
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
