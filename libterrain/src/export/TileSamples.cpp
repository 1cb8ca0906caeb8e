#include "export/TileSamples.hpp"

#include <terrain/HeightTileSource.hpp>
#include <terrain/Heightfield.hpp>

#include "core/GridNormal.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace terrain::detail {

TileSamples::TileSamples(const Heightfield& field)
    : m_field(&field)
    , m_origin(field.origin())
    , m_spacing(field.spacing())
    , m_width(field.width())
    , m_height(field.height()) {}

TileSamples TileSamples::window(const HeightTileSource& source, int level, double column0,
                                double row0, double column1, double row1, int margin) {
    const HeightTileSourceInfo& info = source.info();
    TileSamples out;
    out.m_origin = glm::dvec2(info.origin);
    out.m_spacing = glm::dvec2(info.spacing);
    out.m_width = info.width;
    out.m_height = info.height;
    out.m_step = HeightTileSourceInfo::step(level);
    const int step = out.m_step;
    const int ts = info.tileSize;
    const int tilesX = info.tilesX(level);
    const int tilesZ = info.tilesZ(level);
    // The level's points: tilesX * tileSize + 1 along x (those past the border repeat it).
    auto range = [&](double from, double to, int tiles, int& first, int& count) {
        const int lo = std::max(0, int(std::floor(from / step)) - margin);
        const int hi = std::min(tiles * ts, int(std::ceil(to / step)) + margin);
        first = lo;
        count = std::max(0, hi - lo + 1);
    };
    range(column0, column1, tilesX, out.m_column0, out.m_columns);
    range(row0, row1, tilesZ, out.m_row0, out.m_rows);
    out.m_lastColumn = (info.width - 1) / step;
    out.m_lastRow = (info.height - 1) / step;
    out.m_points.assign(std::size_t(out.m_rows) * std::size_t(out.m_columns), 0.0f);
    // Each point from the tile that owns it (its own grid points; the apron is not needed).
    std::unordered_map<HeightTileKey, HeightTile> tiles;
    for (int r = 0; r < out.m_rows; ++r) {
        const int pr = out.m_row0 + r;
        const int tz = std::min(pr / ts, tilesZ - 1);
        for (int c = 0; c < out.m_columns; ++c) {
            const int pc = out.m_column0 + c;
            const int tx = std::min(pc / ts, tilesX - 1);
            const HeightTileKey key{level, tx, tz};
            auto it = tiles.find(key);
            if (it == tiles.end()) {
                it = tiles.emplace(key, source.read(key)).first;
            }
            out.m_points[std::size_t(r) * std::size_t(out.m_columns) + std::size_t(c)] =
                it->second.at(pc - tx * ts + 1, pr - tz * ts + 1);
        }
    }
    return out;
}

float TileSamples::at(int pointRow, int pointColumn) const {
    // The margin covers every tap a tile makes; clamping only keeps a stray one in bounds.
    const int r = std::clamp(pointRow - m_row0, 0, m_rows - 1);
    const int c = std::clamp(pointColumn - m_column0, 0, m_columns - 1);
    return m_points[std::size_t(r) * std::size_t(m_columns) + std::size_t(c)];
}

bool TileSamples::isHole(int i, int j) const {
    return m_field != nullptr ? m_field->isHole(i, j) : std::isnan(at(i / m_step, j / m_step));
}

double TileSamples::sample(int i, int j) const {
    return m_field != nullptr ? double(m_field->sample(i, j)) : double(at(i / m_step, j / m_step));
}

glm::vec3 TileSamples::pointNormal(int i, int j) const {
    // Heightfield::normal on the level's points (2^level samples apart), so level 0 gives the
    // field's own normals bit for bit; a hole tap reads the point itself.
    const float centre = at(i, j);
    if (std::isnan(centre)) {
        return {0.0f, 1.0f, 0.0f};
    }
    return gridNormal(i, j, m_lastColumn + 1, m_lastRow + 1, float(m_spacing.x) * float(m_step),
                      float(m_spacing.y) * float(m_step), [&](int a, int b) {
                          const float v = at(a, b);
                          return std::isnan(v) ? centre : v;
                      });
}

glm::vec3 TileSamples::normalAt(float x, float z) const {
    if (m_field != nullptr) {
        return m_field->normalAt(x, z);
    }
    // Heightfield::sampleAt and cellAt over the level's points inside the field.
    const int w = m_lastColumn + 1;
    const int h = m_lastRow + 1;
    if (w < 2 || h < 2) {
        return {0.0f, 1.0f, 0.0f};
    }
    float u = (x - float(m_origin.x)) / float(m_spacing.x) / float(m_step);
    float v = (z - float(m_origin.y)) / float(m_spacing.y) / float(m_step);
    u = u >= 0.0f ? std::min(u, float(w - 1)) : 0.0f;
    v = v >= 0.0f ? std::min(v, float(h - 1)) : 0.0f;
    const int j = std::min(int(u), w - 2);
    const int i = std::min(int(v), h - 2);
    const float fi = v - float(i);
    const float fj = u - float(j);
    const glm::vec3 top = glm::mix(pointNormal(i, j), pointNormal(i, j + 1), fj);
    const glm::vec3 bottom = glm::mix(pointNormal(i + 1, j), pointNormal(i + 1, j + 1), fj);
    return glm::normalize(glm::mix(top, bottom, fi));
}

} // namespace terrain::detail
