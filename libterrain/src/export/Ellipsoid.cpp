#include "export/Ellipsoid.hpp"

#include <glm/geometric.hpp>

#include <cmath>

namespace terrain::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

double radians(double degrees) {
    return degrees * (kPi / 180.0);
}

} // namespace

glm::dvec3 geodeticSurfaceNormal(double longitudeDegrees, double latitudeDegrees) {
    const double lon = radians(longitudeDegrees);
    const double lat = radians(latitudeDegrees);
    return {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
}

glm::dvec3 geodeticToEcef(double longitudeDegrees, double latitudeDegrees, double height) {
    // Cesium's Cartographic -> Cartesian3: the surface point is radii^2 * n / |radii * n|.
    const glm::dvec3 n = geodeticSurfaceNormal(longitudeDegrees, latitudeDegrees);
    const glm::dvec3 radiiSquared = Wgs84::radii() * Wgs84::radii();
    const glm::dvec3 k = radiiSquared * n;
    const double gamma = std::sqrt(glm::dot(n, k));
    return k / gamma + n * height;
}

glm::dmat3 eastNorthUpToEcef(double longitudeDegrees, double latitudeDegrees) {
    const double lon = radians(longitudeDegrees);
    const glm::dvec3 up = geodeticSurfaceNormal(longitudeDegrees, latitudeDegrees);
    const glm::dvec3 east{-std::sin(lon), std::cos(lon), 0.0};
    const glm::dvec3 north = glm::cross(up, east);
    return glm::dmat3(east, north, up);
}

} // namespace terrain::detail
