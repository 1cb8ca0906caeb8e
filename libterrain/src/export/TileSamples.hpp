#pragma once
// The source samples an export tile is made from: its grid is sampled from them, its error
// measured against them and its normals taken from them. Either a heightfield in memory, whole
// and at full resolution, or a window of one level of a HeightTileSource read for the tile, so
// a raster bigger than memory exports a tile at a time.
//
// Indices are always the field's full-resolution (level 0) sample indices; a window of level L
// holds the points whose indices are multiples of step() = 2^L (the last ones past the field's
// border repeat it, as the source's tiles do).

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstddef>
#include <vector>

namespace terrain {
class Heightfield;
class HeightTileSource;
} // namespace terrain

namespace terrain::detail {

class TileSamples {
public:
    // The whole field, step 1.
    explicit TileSamples(const Heightfield& field);
    // The points of `level` whose level-0 columns lie in [column0, column1] and rows in
    // [row0, row1] (widened to whole points of the level, and by `margin` points more on every
    // side for bilinear taps and normals), read from `source`'s tiles. Throws Error naming the
    // source when a read fails.
    static TileSamples window(const HeightTileSource& source, int level, double column0,
                              double row0, double column1, double row1, int margin = 2);

    glm::dvec2 origin() const { return m_origin; }
    glm::dvec2 spacing() const { return m_spacing; }
    int width() const { return m_width; }
    int height() const { return m_height; }
    // Level-0 samples between the points held: 1 in memory, 2^level for a window.
    int step() const { return m_step; }
    // Points a window holds (0 for a field in memory, which holds none of its own).
    std::size_t pointCount() const { return m_points.size(); }

    // At level-0 indices that are multiples of step() inside what is held.
    bool isHole(int i, int j) const;
    double sample(int i, int j) const;
    // The smooth normal at world (x, z) as Heightfield::normalAt computes it, over the points
    // held (a window of level 0 gives the same bits as the field it was read from, where it has
    // no holes; a hole beside a point counts as that point's own height).
    glm::vec3 normalAt(float x, float z) const;

private:
    TileSamples() = default;
    float at(int pointRow, int pointColumn) const; // window only, in points of the level
    glm::vec3 pointNormal(int pointRow, int pointColumn) const;

    const Heightfield* m_field = nullptr;
    glm::dvec2 m_origin{0.0};
    glm::dvec2 m_spacing{1.0};
    int m_width = 0;
    int m_height = 0;
    int m_step = 1;
    // Window: points [m_row0, m_row0 + m_rows) x [m_column0, m_column0 + m_columns) of the
    // level, row-major, NaN at holes; m_lastRow/m_lastColumn: the level's last point inside the
    // field.
    int m_row0 = 0;
    int m_column0 = 0;
    int m_rows = 0;
    int m_columns = 0;
    int m_lastRow = 0;
    int m_lastColumn = 0;
    std::vector<float> m_points;
};

} // namespace terrain::detail
