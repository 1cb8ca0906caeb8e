// 3D Tiles 1.1 as a TileFormat: tiles/{level}/{x}/{y}.glb (and water/... as a second content),
// subtrees/{level}/{x}/{y}.subtree and tileset.json with implicit quadtree tiling.
#include "export/ImplicitSubtree.hpp"
#include "export/TileFormat.hpp"
#include "export/TileGlb.hpp"
#include "export/TilesetJson.hpp"

#include <terrain/Error.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>

namespace terrain::detail {
namespace {

namespace fs = std::filesystem;

// Levels per .subtree file: 4^6 child-subtree bits are 512 bytes, and a pyramid of up to six
// levels (a 16k DEM) needs one file.
constexpr int kSubtreeLevels = 6;
// Points per side of a tile's water surface: enough to follow the globe's curvature.
constexpr int kWaterSide = 17;
// The terrain's material: a neutral ground colour (linear), lit by the viewer.
constexpr std::array<float, 4> kTerrainColour{0.33f, 0.30f, 0.24f, 1.0f};
constexpr std::array<float, 4> kWaterColour{0.05f, 0.18f, 0.30f, 1.0f};

fs::path tilePath(const char* folder, const TileId& id) {
    return fs::path(folder) / std::to_string(id.level) / std::to_string(id.x) /
           (std::to_string(id.y) + ".glb");
}

// The local frame (east, north, up) -> the glTF frame of the content (+y up): (e, u, -n).
glm::dvec3 toGltf(const glm::dvec3& enu) {
    return {enu.x, enu.z, -enu.y};
}

// The JSON chunk of a glb file (the first chunk, as the container requires).
nlohmann::json readGlbJson(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::uint32_t header[5] = {};
    in.read(reinterpret_cast<char*>(header), sizeof header);
    if (!in || header[0] != 0x46546C67u || header[4] != 0x4E4F534Au) {
        throw Error(ErrorCode::BadData, "tiles: '" + path.string() + "' is not a glb file");
    }
    std::string text(header[3], '\0');
    in.read(text.data(), std::streamsize(text.size()));
    if (!in) {
        throw Error(ErrorCode::BadData, "tiles: '" + path.string() + "' is truncated");
    }
    return nlohmann::json::parse(text, nullptr, false);
}

class ThreeDTilesFormat final : public TileFormat {
public:
    ThreeDTilesFormat(const TileScheme& scheme, const FieldFrame& field, const TileExportDesc& desc)
        : m_scheme(scheme)
        , m_desc(desc)
        , m_waterLevel(desc.scene.water.level)
        , m_minHeight(field.minHeight())
        , m_maxHeight(field.maxHeight()) {}

    TileMeshOptions meshOptions(const TilePyramidPlan& plan, int level) const override {
        return {plan.budget[std::size_t(level)], false};
    }

    TileContent contentOf(const TileGrid& grid) const override {
        TileContent content;
        for (int r = 0; r < grid.cells && !content.terrain; ++r) {
            for (int c = 0; c < grid.cells; ++c) {
                if (grid.state[grid.index(r, c)] == GridPoint::Valid &&
                    grid.state[grid.index(r, c + 1)] == GridPoint::Valid &&
                    grid.state[grid.index(r + 1, c)] == GridPoint::Valid &&
                    grid.state[grid.index(r + 1, c + 1)] == GridPoint::Valid) {
                    content.terrain = true;
                    break;
                }
            }
        }
        if (m_desc.water) {
            for (std::size_t k = 0; k < grid.state.size() && !content.water; ++k) {
                content.water = grid.state[k] == GridPoint::Valid && grid.height[k] < m_waterLevel;
            }
        }
        return content;
    }

    std::vector<fs::path> contentPaths(const TileId& id,
                                       const TileContent& content) const override {
        std::vector<fs::path> paths;
        if (content.terrain) {
            paths.push_back(tilePath("tiles", id));
        }
        if (content.water) {
            paths.push_back(tilePath("water", id));
        }
        return paths;
    }

    std::vector<TileFile> encode(const TileId& id, const TileGrid&, const TileMesh& mesh,
                                 const TileContent& content,
                                 const TileIndexInputs&) const override {
        const std::string name =
            std::to_string(id.level) + "/" + std::to_string(id.x) + "/" + std::to_string(id.y);
        std::vector<TileFile> files;
        if (content.terrain && !mesh.empty()) {
            TileGlbMesh glb;
            glb.name = "terrain " + name;
            glb.baseColour = kTerrainColour;
            glb.positions.reserve(mesh.output.size());
            for (const glm::dvec3& p : mesh.output) {
                glb.positions.push_back(toGltf(p));
            }
            glb.normals = mesh.normals; // the world frame is the glTF frame's orientation
            glb.indices = mesh.indices;
            glb.extras = {{"tile", name}, {"measuredError", mesh.measuredError}};
            files.push_back({tilePath("tiles", id), encodeTileGlb(glb, m_desc.compress)});
        }
        if (content.water) {
            files.push_back(
                {tilePath("water", id), encodeTileGlb(water(id, name), m_desc.compress)});
        }
        return files;
    }

    double measuredErrorOf(const fs::path& directory, const TileId& id,
                           const TileContent& content) const override {
        if (!content.terrain) {
            return 0.0;
        }
        const fs::path path = directory / tilePath("tiles", id);
        const nlohmann::json doc = readGlbJson(path);
        const nlohmann::json* extras = nullptr;
        if (doc.is_object() && doc.contains("scenes") && doc["scenes"].is_array() &&
            !doc["scenes"].empty() && doc["scenes"][0].contains("extras")) {
            extras = &doc["scenes"][0]["extras"];
        }
        if (extras == nullptr || !extras->contains("measuredError") ||
            !(*extras)["measuredError"].is_number()) {
            throw Error(ErrorCode::BadData, "tiles: '" + path.string() +
                                                "' has no measuredError: not written by this "
                                                "exporter");
        }
        return (*extras)["measuredError"].get<double>();
    }

    std::vector<double> announcedErrors(const TileIndexInputs& inputs) const override {
        const TilePyramidPlan& plan = *inputs.plan;
        // Implicit tiling halves the root's error at each level: the root's is the smallest
        // that covers every level's budget and every level's measured error.
        double root = plan.budget[0];
        for (int level = 0; level <= plan.maxLevel; ++level) {
            root =
                std::max(root, inputs.measuredError[std::size_t(level)] * std::ldexp(1.0, level));
        }
        std::vector<double> errors;
        for (int level = 0; level <= plan.maxLevel; ++level) {
            errors.push_back(root / std::ldexp(1.0, level));
        }
        return errors;
    }

    std::vector<TileFile> index(const TileIndexInputs& inputs) const override {
        const TilePyramidPlan& plan = *inputs.plan;
        const int subtreeLevels = std::min(kSubtreeLevels, plan.maxLevel + 1);
        auto indexOf = [&](const QuadtreeTile& t) {
            return plan.indexOf({t.level, int(t.x), int(t.y)});
        };
        SubtreeAvailability availability;
        availability.tileAvailable = [&](const QuadtreeTile& t) { return indexOf(t) >= 0; };
        availability.contentAvailable.push_back([&](const QuadtreeTile& t) {
            const long k = indexOf(t);
            return k >= 0 && inputs.contents[std::size_t(k)].terrain;
        });
        if (m_desc.water) {
            availability.contentAvailable.push_back([&](const QuadtreeTile& t) {
                const long k = indexOf(t);
                return k >= 0 && inputs.contents[std::size_t(k)].water;
            });
        }
        availability.childSubtreeAvailable = availability.tileAvailable;

        std::vector<TileFile> files;
        for (int level = 0; level <= plan.maxLevel; level += subtreeLevels) {
            const TileScheme::TileRange& r = plan.ranges[std::size_t(level)];
            for (int y = r.y0; y <= r.y1; ++y) {
                for (int x = r.x0; x <= r.x1; ++x) {
                    const QuadtreeTile root{level, std::uint32_t(x), std::uint32_t(y)};
                    files.push_back({fs::path("subtrees") / std::to_string(level) /
                                         std::to_string(x) / (std::to_string(y) + ".subtree"),
                                     encodeSubtree(subtreeLevels, root, availability)});
                }
            }
        }

        const std::vector<double> errors = announcedErrors(inputs);
        TilesetJsonDesc tileset;
        tileset.generator = "libterrain";
        tileset.rootGeometricError = errors[0];
        tileset.box = rootBox(inputs);
        // The error of drawing none of the tileset: at least the whole terrain's size (the
        // root box's half-diagonal), or viewers drop it from sight at a few kilometres
        // (CesiumJS at its default screen-space error of 16 did, with twice the root's error).
        const double halfDiagonal =
            std::sqrt(tileset.box[3] * tileset.box[3] + tileset.box[7] * tileset.box[7] +
                      tileset.box[11] * tileset.box[11]);
        tileset.geometricError = std::max(2.0 * errors[0], halfDiagonal);
        glm::dvec2 origin{0.0};
        if (m_scheme.originOnGlobe(origin)) {
            tileset.transform = eastNorthUpToEcefTransform(origin.x, origin.y, 0.0);
        }
        tileset.contentUris = {"tiles/{level}/{x}/{y}.glb"};
        if (m_desc.water) {
            tileset.contentUris.push_back("water/{level}/{x}/{y}.glb");
        }
        tileset.subtreeLevels = subtreeLevels;
        tileset.availableLevels = plan.maxLevel + 1;
        const std::string text = makeTilesetJson(tileset).dump(1);
        files.push_back({"tileset.json", std::vector<std::uint8_t>(text.begin(), text.end())});
        return files;
    }

private:
    // The root rectangle from the lowest to the highest point the tiles can have: the data's
    // height range (and the water's), over the ground, which falls away from the origin on the
    // globe.
    std::array<double, 12> rootBox(const TileIndexInputs& inputs) const {
        const SchemeRect& r = m_scheme.rootRect();
        const double low =
            std::min({double(m_minHeight), double(m_waterLevel), inputs.lowestHeight});
        const double high =
            std::max({double(m_maxHeight), double(m_waterLevel), inputs.highestHeight});
        double bottom = std::numeric_limits<double>::max();
        double top = -std::numeric_limits<double>::max();
        for (const glm::dvec2 p : {glm::dvec2(r.west, r.south), glm::dvec2(r.east, r.south),
                                   glm::dvec2(r.west, r.north), glm::dvec2(r.east, r.north),
                                   glm::dvec2(0.5 * (r.west + r.east), 0.5 * (r.south + r.north)),
                                   glm::dvec2(0.0, 0.0)}) {
            bottom = std::min(bottom, m_scheme.outputPosition(p, low).z);
            top = std::max(top, m_scheme.outputPosition(p, high).z);
        }
        // In glTF terms (y up, z south), which is what boxFromGltfBounds takes.
        return boxFromGltfBounds({r.west, bottom, -r.north}, {r.east, top, -r.south});
    }

    // The water of a tile: a flat grid at the water level over the tile's rectangle, bent
    // with the ground of the globe.
    TileGlbMesh water(const TileId& id, const std::string& name) const {
        const SchemeRect rect = m_scheme.tileRect(id);
        TileGlbMesh mesh;
        mesh.name = "water " + name;
        mesh.baseColour = kWaterColour;
        for (int r = 0; r < kWaterSide; ++r) {
            const double tv = double(r) / (kWaterSide - 1);
            for (int c = 0; c < kWaterSide; ++c) {
                const double tu = double(c) / (kWaterSide - 1);
                const glm::dvec2 p{(1.0 - tu) * rect.west + tu * rect.east,
                                   (1.0 - tv) * rect.north + tv * rect.south};
                mesh.positions.push_back(toGltf(m_scheme.outputPosition(p, m_waterLevel)));
                mesh.normals.push_back({0.0f, 1.0f, 0.0f});
            }
        }
        for (int r = 0; r + 1 < kWaterSide; ++r) {
            for (int c = 0; c + 1 < kWaterSide; ++c) {
                const auto nw = std::uint32_t(r * kWaterSide + c);
                const auto ne = nw + 1;
                const auto sw = nw + kWaterSide;
                const auto se = sw + 1;
                mesh.indices.insert(mesh.indices.end(), {sw, se, ne, sw, ne, nw});
            }
        }
        mesh.extras = {{"tile", name}};
        return mesh;
    }

    const TileScheme& m_scheme;
    TileExportDesc m_desc;
    float m_waterLevel;
    float m_minHeight;
    float m_maxHeight;
};

} // namespace

std::unique_ptr<TileFormat> TileFormat::threeDTiles(const TileScheme& scheme,
                                                    const FieldFrame& field,
                                                    const TileExportDesc& desc) {
    return std::make_unique<ThreeDTilesFormat>(scheme, field, desc);
}

} // namespace terrain::detail
