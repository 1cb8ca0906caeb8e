#pragma once
// The WGS84 ellipsoid, for the tiled exports that place terrain on the globe: geodetic
// coordinates to Earth-centred, Earth-fixed (ECEF) metres and the local east-north-up frame.
// Closed-form formulas (the ones CesiumJS uses), so the tiles agree with the viewers.

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace terrain::detail {

struct Wgs84 {
    static constexpr double kSemiMajorAxis = 6378137.0;
    static constexpr double kFlattening = 1.0 / 298.257223563;
    static constexpr double kSemiMinorAxis = kSemiMajorAxis * (1.0 - kFlattening);
    // The radii along ECEF x, y, z.
    static glm::dvec3 radii() { return {kSemiMajorAxis, kSemiMajorAxis, kSemiMinorAxis}; }
};

// ECEF position of longitude and latitude (degrees) at `height` metres above the ellipsoid.
glm::dvec3 geodeticToEcef(double longitudeDegrees, double latitudeDegrees, double height);

// The unit normal of the ellipsoid at a geodetic position: the "up" of its local frame.
glm::dvec3 geodeticSurfaceNormal(double longitudeDegrees, double latitudeDegrees);

// Columns: east, north, up at a geodetic position, in ECEF. Multiplying a vector in the local
// east-north-up frame by it gives the ECEF vector.
glm::dmat3 eastNorthUpToEcef(double longitudeDegrees, double latitudeDegrees);

} // namespace terrain::detail
