// quantized-mesh-1.0 as a TileFormat: {z}/{x}/{y}.terrain tiles in the geodetic TMS scheme and
// layer.json, with the oct-encoded normals, water mask and metadata (child availability)
// extensions.
#include "export/QuantizedMesh.hpp"
#include "export/TileFormat.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>

namespace terrain::detail {
namespace {

namespace fs = std::filesystem;

constexpr int kWaterMaskSide = 256;

// Rectangles covering the tiles of `level` whose content `has` says is there: runs along each
// row, merged with the row below while they match (layer.json's "available" form).
template <typename Has>
nlohmann::json availableRectangles(const TileScheme::TileRange& range, Has&& has) {
    struct Run {
        int x0, x1, y0, y1;
    };
    std::vector<Run> open;
    std::vector<Run> closed;
    for (int y = range.y0; y <= range.y1; ++y) {
        std::vector<Run> row;
        for (int x = range.x0; x <= range.x1; ++x) {
            if (!has(x, y)) {
                continue;
            }
            if (!row.empty() && row.back().x1 == x - 1) {
                row.back().x1 = x;
            } else {
                row.push_back({x, x, y, y});
            }
        }
        std::vector<Run> next;
        for (Run& r : row) {
            auto same = std::find_if(open.begin(), open.end(),
                                     [&](const Run& o) { return o.x0 == r.x0 && o.x1 == r.x1; });
            if (same != open.end()) {
                same->y1 = y;
                next.push_back(*same);
                open.erase(same);
            } else {
                next.push_back(r);
            }
        }
        closed.insert(closed.end(), open.begin(), open.end());
        open = std::move(next);
    }
    closed.insert(closed.end(), open.begin(), open.end());
    std::sort(closed.begin(), closed.end(),
              [](const Run& a, const Run& b) { return a.y0 != b.y0 ? a.y0 < b.y0 : a.x0 < b.x0; });
    nlohmann::json out = nlohmann::json::array();
    for (const Run& r : closed) {
        out.push_back({{"startX", r.x0}, {"startY", r.y0}, {"endX", r.x1}, {"endY", r.y1}});
    }
    return out;
}

class QuantizedMeshFormat final : public TileFormat {
public:
    QuantizedMeshFormat(const TileScheme& scheme, const TileExportDesc& desc)
        : m_scheme(scheme)
        , m_desc(desc) {}

    TileMeshOptions meshOptions(const TilePyramidPlan& plan, int level) const override {
        return {plan.budget[std::size_t(level)], true};
    }

    TileContent contentOf(const TileGrid& grid) const override {
        // Ground off the data is drawn too, so only holes can leave a tile without triangles.
        for (int r = 0; r < grid.cells; ++r) {
            for (int c = 0; c < grid.cells; ++c) {
                if (grid.state[grid.index(r, c)] != GridPoint::Hole &&
                    grid.state[grid.index(r, c + 1)] != GridPoint::Hole &&
                    grid.state[grid.index(r + 1, c)] != GridPoint::Hole &&
                    grid.state[grid.index(r + 1, c + 1)] != GridPoint::Hole) {
                    return {true, false};
                }
            }
        }
        return {};
    }

    std::vector<fs::path> contentPaths(const TileId& id,
                                       const TileContent& content) const override {
        if (!content.terrain) {
            return {};
        }
        return {fs::path(std::to_string(id.level)) / std::to_string(id.x) /
                (std::to_string(id.y) + ".terrain")};
    }

    std::vector<TileFile> encode(const TileId& id, const TileGrid& grid, const TileMesh& mesh,
                                 const TileContent& content,
                                 const TileIndexInputs& inputs) const override {
        QuantizedMeshInput tile;
        const SchemeRect rect = m_scheme.tileRect(id);
        tile.west = rect.west;
        tile.south = rect.south;
        tile.east = rect.east;
        tile.north = rect.north;
        tile.positions = mesh.output;
        tile.indices = mesh.indices;
        if (m_desc.normals) {
            tile.normals.reserve(mesh.normals.size());
            for (const glm::vec3& n : mesh.normals) {
                tile.normals.push_back({n.x, -n.z, n.y}); // world (east, up, south) -> ENU
            }
        }
        if (m_desc.water) {
            tile.waterMask = waterMask(grid);
        }
        tile.metadataJson = childAvailability(id, inputs).dump();
        return {{contentPaths(id, content).front(), encodeQuantizedMesh(tile)}};
    }

    double measuredErrorOf(const fs::path&, const TileId&, const TileContent&) const override {
        return 0.0; // the index does not depend on it: each level's error is CesiumJS's
    }

    std::vector<double> announcedErrors(const TileIndexInputs& inputs) const override {
        std::vector<double> errors;
        for (int level = 0; level <= inputs.plan->maxLevel; ++level) {
            errors.push_back(quantizedMeshLevelError(level));
        }
        return errors;
    }

    std::vector<TileFile> index(const TileIndexInputs& inputs) const override {
        const TilePyramidPlan& plan = *inputs.plan;
        nlohmann::json available = nlohmann::json::array();
        for (int level = 0; level <= plan.maxLevel; ++level) {
            available.push_back(
                availableRectangles(plan.ranges[std::size_t(level)], [&](int x, int y) {
                    return has(inputs, {level, x, y});
                }));
        }
        nlohmann::json extensions = nlohmann::json::array();
        if (m_desc.normals) {
            extensions.push_back(kQuantizedMeshNormalsExtension);
        }
        if (m_desc.water) {
            extensions.push_back(kQuantizedMeshWaterMaskExtension);
        }
        extensions.push_back(kQuantizedMeshMetadataExtension);
        const nlohmann::json layer = {
            {"tilejson", "2.1.0"},
            {"name", "libterrain"},
            {"description", "quantized-mesh-1.0 terrain written by libterrain"},
            {"version", "1.0.0"},
            {"format", "quantized-mesh-1.0"},
            {"scheme", "tms"},
            {"projection", "EPSG:4326"},
            {"tiles", {"{z}/{x}/{y}.terrain"}},
            {"bounds", {-180.0, -90.0, 180.0, 90.0}},
            {"minzoom", 0},
            {"maxzoom", plan.maxLevel},
            {"available", available},
            {"metadataAvailability", 1},
            {"extensions", extensions},
        };
        const std::string text = layer.dump(1);
        return {{"layer.json", std::vector<std::uint8_t>(text.begin(), text.end())}};
    }

private:
    static bool has(const TileIndexInputs& inputs, const TileId& id) {
        const long k = inputs.plan->indexOf(id);
        return k >= 0 && inputs.contents[std::size_t(k)].terrain;
    }

    // The metadata extension: which of the tile's children exist (CesiumJS reads it with
    // layer.json's metadataAvailability 1).
    nlohmann::json childAvailability(const TileId& id, const TileIndexInputs& inputs) const {
        nlohmann::json levels = nlohmann::json::array();
        if (id.level < inputs.plan->maxLevel) {
            const TileScheme::TileRange children{2 * id.x, 2 * id.y, 2 * id.x + 1, 2 * id.y + 1};
            levels.push_back(availableRectangles(children, [&](int x, int y) {
                return has(inputs, {id.level + 1, x, y});
            }));
        }
        return {{"available", levels}};
    }

    // 256 x 256, row 0 north: 255 where the data lies below the water level, 0 elsewhere (land,
    // holes and ground off the data); one byte when the whole tile is one or the other.
    std::vector<std::uint8_t> waterMask(const TileGrid& grid) const {
        std::vector<std::uint8_t> mask(std::size_t(kWaterMaskSide) * kWaterMaskSide);
        const double level = m_desc.scene.water.level;
        for (int r = 0; r < kWaterMaskSide; ++r) {
            for (int c = 0; c < kWaterMaskSide; ++c) {
                // The grid has one more point per side than the mask has cells: the cell's
                // north-west point stands for it.
                const int gr = r * grid.cells / kWaterMaskSide;
                const int gc = c * grid.cells / kWaterMaskSide;
                const std::size_t k = grid.index(gr, gc);
                const bool water = grid.state[k] == GridPoint::Valid && grid.height[k] < level;
                mask[std::size_t(r) * kWaterMaskSide + c] = water ? 255 : 0;
            }
        }
        if (std::all_of(mask.begin(), mask.end(), [&](std::uint8_t v) { return v == mask[0]; })) {
            return {mask[0]};
        }
        return mask;
    }

    const TileScheme& m_scheme;
    TileExportDesc m_desc;
};

} // namespace

std::unique_ptr<TileFormat> TileFormat::quantizedMesh(const TileScheme& scheme,
                                                      const TileExportDesc& desc) {
    return std::make_unique<QuantizedMeshFormat>(scheme, desc);
}

} // namespace terrain::detail
