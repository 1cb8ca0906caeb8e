#include "export/TilePyramid.hpp"

#include <terrain/Error.hpp>

#include "core/DescCheck.hpp"
#include "export/Ellipsoid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace terrain::detail {

double quantizedMeshLevelError(int level) {
    constexpr double kPi = 3.14159265358979323846;
    const double levelZero = Wgs84::kSemiMajorAxis * 2.0 * kPi * 0.25 / (65.0 * 2.0);
    return levelZero / std::ldexp(1.0, level);
}

long TilePyramidPlan::indexOf(const TileId& id) const {
    if (id.level < 0 || id.level > maxLevel) {
        return -1;
    }
    const TileScheme::TileRange& r = ranges[std::size_t(id.level)];
    if (id.x < r.x0 || id.x > r.x1 || id.y < r.y0 || id.y > r.y1) {
        return -1;
    }
    const long columns = r.x1 - r.x0 + 1;
    return long(firstOfLevel[std::size_t(id.level)]) + long(id.y - r.y0) * columns + (id.x - r.x0);
}

TilePyramidPlan planTilePyramid(const TileScheme& scheme, const FieldFrame& field,
                                const TileExportDesc& desc) {
    TilePyramidPlan plan;
    const double spacing = std::min(field.spacing().x, field.spacing().y);
    // A level-L tile spans rootRect / 2^L (along y; x is the same or, geodetic, narrower).
    const double rootMetres =
        std::max(scheme.rootRect().height(), scheme.rootRect().width() / scheme.rootColumns()) *
        scheme.metresPerUnit();
    const double cells = double(TileExportDesc::kTileCells);
    plan.finestLevel =
        std::max(0, int(std::ceil(std::log2(rootMetres / (cells * spacing)) - 1e-9)));
    plan.finestLevel = std::min(plan.finestLevel, TileExportDesc::kMaxLevel);
    plan.maxLevel = desc.maxLevel < 0 ? plan.finestLevel : desc.maxLevel;
    if (plan.maxLevel > plan.finestLevel) {
        throw Error(ErrorCode::InvalidValue,
                    "tiles.maxLevel " + std::to_string(desc.maxLevel) +
                        " is beyond the source's resolution: its " + formatValue(spacing) +
                        " m samples are reached at level " + std::to_string(plan.finestLevel));
    }
    // Half a sample spacing: CesiumJS expects about one cell of its own levels.
    const double leafError = desc.maxError > 0.0f ? double(desc.maxError) : 0.5 * spacing;
    for (int level = 0; level <= plan.maxLevel; ++level) {
        double budget = leafError * std::ldexp(1.0, plan.finestLevel - level);
        if (desc.format == TileExportDesc::Format::QuantizedMesh) {
            budget = std::min(budget, quantizedMeshLevelError(level));
        }
        plan.budget.push_back(budget);
        TileScheme::TileRange range = scheme.tilesOverData(level);
        if (desc.format == TileExportDesc::Format::QuantizedMesh && level == 0) {
            // Both root tiles always: a globe asks for them before anything else.
            range = {0, 0, scheme.rootColumns() - 1, 0};
        }
        plan.ranges.push_back(range);
        plan.firstOfLevel.push_back(plan.tiles.size());
        for (int y = range.y0; y <= range.y1; ++y) {
            for (int x = range.x0; x <= range.x1; ++x) {
                plan.tiles.push_back({level, x, y});
            }
        }
    }
    return plan;
}

} // namespace terrain::detail
