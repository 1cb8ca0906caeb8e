#include "export/TilesetJson.hpp"

#include <terrain/Error.hpp>

#include "export/Ellipsoid.hpp"
#include "export/ImplicitSubtree.hpp"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace terrain::detail {
namespace {

using nlohmann::json;

// Half-axis given to a flat extent: viewers invert the box's axes to cull with it.
constexpr double kMinHalfAxis = 0.01;

bool hasVariables(const std::string& uri) {
    return uri.find("{level}") != std::string::npos && uri.find("{x}") != std::string::npos &&
           uri.find("{y}") != std::string::npos;
}

} // namespace

void TilesetJsonDesc::validate() const {
    auto fail = [](const char* field, const std::string& what) {
        throw Error(ErrorCode::InvalidValue, std::string("TilesetJsonDesc.") + field + ": " + what);
    };
    if (!(geometricError >= 0.0) || !std::isfinite(geometricError)) {
        fail("geometricError", "must be a finite number of metres >= 0");
    }
    if (!(rootGeometricError >= 0.0) || !std::isfinite(rootGeometricError)) {
        fail("rootGeometricError", "must be a finite number of metres >= 0");
    }
    if (!std::all_of(box.begin(), box.end(), [](double v) { return std::isfinite(v); })) {
        fail("box", "must be 12 finite numbers");
    }
    if (transform && !std::all_of(transform->begin(), transform->end(),
                                  [](double v) { return std::isfinite(v); })) {
        fail("transform", "must be 16 finite numbers");
    }
    if (transform && ((*transform)[3] != 0.0 || (*transform)[7] != 0.0 || (*transform)[11] != 0.0 ||
                      (*transform)[15] != 1.0)) {
        fail("transform", "must be affine (last row 0, 0, 0, 1)");
    }
    for (const std::string& uri : contentUris) {
        if (!hasVariables(uri)) {
            fail("contentUris", "'" + uri + "' must contain {level}, {x} and {y}");
        }
    }
    if (subtreeLevels < 1 || subtreeLevels > kMaxSubtreeLevels) {
        fail("subtreeLevels",
             std::to_string(subtreeLevels) + " must be in 1.." + std::to_string(kMaxSubtreeLevels));
    }
    if (availableLevels < 1 || availableLevels > 31) {
        fail("availableLevels", std::to_string(availableLevels) + " must be in 1..31");
    }
    if (!hasVariables(subtreeUri)) {
        fail("subtreeUri", "'" + subtreeUri + "' must contain {level}, {x} and {y}");
    }
}

nlohmann::json makeTilesetJson(const TilesetJsonDesc& desc) {
    desc.validate();
    json root = {{"boundingVolume", {{"box", desc.box}}},
                 {"geometricError", desc.rootGeometricError},
                 {"refine", "REPLACE"}};
    if (desc.transform) {
        root["transform"] = *desc.transform;
    }
    // One content as "content", for 3D Tiles 1.0 readers; several as "contents".
    if (desc.contentUris.size() == 1) {
        root["content"] = {{"uri", desc.contentUris[0]}};
    } else if (!desc.contentUris.empty()) {
        json contents = json::array();
        for (const std::string& uri : desc.contentUris) {
            contents.push_back({{"uri", uri}});
        }
        root["contents"] = contents;
    }
    root["implicitTiling"] = {{"subdivisionScheme", "QUADTREE"},
                              {"subtreeLevels", desc.subtreeLevels},
                              {"availableLevels", desc.availableLevels},
                              {"subtrees", {{"uri", desc.subtreeUri}}}};
    return {{"asset", {{"version", "1.1"}, {"generator", desc.generator}}},
            {"geometricError", desc.geometricError},
            {"root", root}};
}

std::array<double, 12> boxFromGltfBounds(const glm::dvec3& min, const glm::dvec3& max) {
    // glTF (x, y, z) is (x, -z, y) in the z-up frame: -z is north when +z is south.
    const glm::dvec3 low(min.x, -max.z, min.y);
    const glm::dvec3 high(max.x, -min.z, max.y);
    const glm::dvec3 centre = (low + high) * 0.5;
    const glm::dvec3 half = glm::max((high - low) * 0.5, glm::dvec3(kMinHalfAxis));
    return {centre.x, centre.y, centre.z, half.x, 0.0, 0.0, 0.0, half.y, 0.0, 0.0, 0.0, half.z};
}

std::array<double, 16> eastNorthUpToEcefTransform(double longitudeDegrees, double latitudeDegrees,
                                                  double height) {
    const glm::dmat3 axes = eastNorthUpToEcef(longitudeDegrees, latitudeDegrees);
    const glm::dvec3 origin = geodeticToEcef(longitudeDegrees, latitudeDegrees, height);
    std::array<double, 16> m{};
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            m[std::size_t(4 * c + r)] = axes[c][r]; // glm is column-major too
        }
    }
    m[12] = origin.x;
    m[13] = origin.y;
    m[14] = origin.z;
    m[15] = 1.0;
    return m;
}

} // namespace terrain::detail
