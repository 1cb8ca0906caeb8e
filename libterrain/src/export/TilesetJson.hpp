#pragma once

// The tileset.json of a 3D Tiles 1.1 implicit quadtree: one root tile whose implicitTiling
// names the tile contents and the .subtree files by template URIs.

#include <glm/vec3.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace terrain::detail {

struct TilesetJsonDesc {
    std::string generator = "libterrain"; // asset.generator
    double geometricError = 0.0;          // metres; the tileset's, at which the root shows
    double rootGeometricError = 0.0;      // metres; the root tile's, halved at each level
    // Root bounding box in the root's z-up frame: centre, then the x, y and z half-axes. The
    // quadtree halves it along x and y, so tile x grows along the first half-axis and tile y
    // along the second (see boxFromGltfBounds).
    std::array<double, 12> box{};
    // Root transform, column-major, from the root's frame to the tileset's (ECEF for
    // georeferenced terrain: eastNorthUpToEcefTransform); none: the identity.
    std::optional<std::array<double, 16>> transform;
    // Content template URIs: none, one ("content") or more ("contents"), e.g.
    // "tiles/{level}/{x}/{y}.glb" and "water/{level}/{x}/{y}.glb"; relative to tileset.json.
    std::vector<std::string> contentUris{"tiles/{level}/{x}/{y}.glb"};
    int subtreeLevels = 4;   // levels in each .subtree, 1..kMaxSubtreeLevels
    int availableLevels = 1; // levels of the whole quadtree with available tiles, >= 1
    std::string subtreeUri = "subtrees/{level}/{x}/{y}.subtree";

    // Throws Error(InvalidValue) naming the field.
    void validate() const;
};

nlohmann::json makeTilesetJson(const TilesetJsonDesc& desc);

// The root box around glTF (+y up) bounds, in the z-up frame 3D Tiles turns glTF content into
// (x, y, z) -> (x, -z, y): for the library's frame (+x east, +y up, +z south) that is
// east-north-up. A flat extent gets a small half-axis, so that the box keeps a volume.
std::array<double, 12> boxFromGltfBounds(const glm::dvec3& min, const glm::dvec3& max);

// Column-major 4x4 from the east-north-up frame at a geodetic position (degrees, metres above
// the WGS84 ellipsoid) to ECEF: its columns are east, north, up and the position.
std::array<double, 16> eastNorthUpToEcefTransform(double longitudeDegrees, double latitudeDegrees,
                                                  double height);

} // namespace terrain::detail
