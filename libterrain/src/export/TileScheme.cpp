#include "export/TileScheme.hpp"

#include <terrain/Error.hpp>

#include "core/Gdal.hpp"
#include "export/Ellipsoid.hpp"

#include <ogr_spatialref.h>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace terrain::detail {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using TransformPtr = std::unique_ptr<OGRCoordinateTransformation>;

OGRSpatialReference crsFromWkt(const std::string& wkt, const std::string& name) {
    OGRSpatialReference crs;
    if (wkt.empty() || crs.importFromWkt(wkt.c_str()) != OGRERR_NONE) {
        throw Error(ErrorCode::InvalidValue,
                    "'" + name +
                        "' has no coordinate reference system, so it has no place on "
                        "the globe; give it one with gdal_translate -a_srs");
    }
    crs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    return crs;
}

OGRSpatialReference crsFromEpsg(int code) {
    OGRSpatialReference crs;
    crs.importFromEPSG(code);
    crs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER); // longitude first
    return crs;
}

TransformPtr makeTransform(const OGRSpatialReference& from, const OGRSpatialReference& to) {
    TransformPtr t(OGRCreateCoordinateTransformation(&from, &to));
    if (!t) {
        throw Error(ErrorCode::InvalidValue, "no coordinate transformation between the "
                                             "heightfield's CRS and WGS84: " +
                                                 GdalErrorScope::lastMessage());
    }
    return t;
}

// OGR transformations are not thread-safe: each thread makes its own, once per scheme and
// direction, keyed by an id no later scheme reuses (addresses can be).
std::atomic<unsigned long long> g_nextSchemeId{1};

struct TransformRecipe {
    std::string fromWkt; // empty: EPSG code
    int fromEpsg = 0;
    std::string toWkt;
    int toEpsg = 0;
};

OGRCoordinateTransformation& threadTransform(unsigned long long id, const TransformRecipe& r) {
    thread_local std::map<unsigned long long, TransformPtr> cache;
    auto it = cache.find(id);
    if (it == cache.end()) {
        GdalErrorScope errors;
        const OGRSpatialReference from =
            r.fromWkt.empty() ? crsFromEpsg(r.fromEpsg) : crsFromWkt(r.fromWkt, "heightfield");
        const OGRSpatialReference to =
            r.toWkt.empty() ? crsFromEpsg(r.toEpsg) : crsFromWkt(r.toWkt, "heightfield");
        it = cache.emplace(id, makeTransform(from, to)).first;
    }
    return *it->second;
}

// World (x, z) of the field <-> its grid CRS coordinates.
struct GridFrame {
    glm::dvec2 origin{0.0};
    double unitMetres = 1.0;
    glm::dvec2 toWorld(double gx, double gy) const {
        return {(gx - origin.x) * unitMetres, -(gy - origin.y) * unitMetres};
    }
    glm::dvec2 toGrid(const glm::dvec2& world) const {
        return {origin.x + world.x / unitMetres, origin.y - world.y / unitMetres};
    }
};

// Points along the boundary of the field's samples, world (x, z): what the data rectangle of
// a scheme is the bounding box of (a projected rectangle's edges bend on the globe).
std::vector<glm::dvec2> boundaryPoints(const FieldFrame& field, const SampleRegion& region) {
    constexpr int kPerSide = 64;
    const glm::dvec2 origin{field.origin()};
    const glm::dvec2 spacing{field.spacing()};
    const glm::dvec2 lo = origin + spacing * glm::dvec2(region.j0, region.i0);
    const glm::dvec2 hi = origin + spacing * glm::dvec2(region.j1, region.i1);
    std::vector<glm::dvec2> points;
    for (int k = 0; k <= kPerSide; ++k) {
        const double t = double(k) / kPerSide;
        const double x = (1.0 - t) * lo.x + t * hi.x;
        const double z = (1.0 - t) * lo.y + t * hi.y;
        points.insert(points.end(), {{x, lo.y}, {x, hi.y}, {lo.x, z}, {hi.x, z}});
    }
    return points;
}

SchemeRect boundsOf(const std::vector<glm::dvec2>& points) {
    SchemeRect r{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                 -std::numeric_limits<double>::max(), -std::numeric_limits<double>::max()};
    for (const glm::dvec2& p : points) {
        r.west = std::min(r.west, p.x);
        r.east = std::max(r.east, p.x);
        r.south = std::min(r.south, p.y);
        r.north = std::max(r.north, p.y);
    }
    return r;
}

// A plain image: the local frame is the world frame itself, east = x, north = -z.
class PlainLocalScheme final : public TileScheme {
public:
    PlainLocalScheme(const FieldFrame& field, const SampleRegion& region) {
        m_region = region;
        const std::vector<glm::dvec2> corners = boundaryPoints(field, region);
        const SchemeRect world = boundsOf(corners); // x and z
        m_data = {world.west, -world.north, world.east, -world.south};
        m_root = m_data;
    }
    void toWorld(std::span<const glm::dvec2> scheme, std::span<glm::dvec2> world) const override {
        for (std::size_t k = 0; k < scheme.size(); ++k) {
            world[k] = {scheme[k].x, -scheme[k].y};
        }
    }
    glm::dvec3 outputPosition(const glm::dvec2& p, double h) const override {
        return {p.x, p.y, h};
    }
    bool originOnGlobe(glm::dvec2&) const override { return false; }
    double metresPerUnit() const override { return 1.0; }
};

// A georeferenced field's 3D Tiles frame: east-north-up metres at the world origin on WGS84.
// A scheme point (e, n) stands for the vertical line through it; its ground is where that line
// meets the ellipsoid, approximated by the sphere of the origin's mean radius of curvature
// (centimetres over tens of kilometres). Heights go up the root's vertical, so a point h metres
// high d metres from the origin leans by h * d / R (2.4 m for 1 km at 15 km).
class GlobeLocalScheme final : public TileScheme {
public:
    GlobeLocalScheme(const FieldFrame& field, const SampleRegion& region, const std::string& name) {
        m_region = region;
        const Georeference& geo = *field.georeference();
        m_grid = {geo.originInGrid, geo.gridUnitMetres};
        m_toEcef = {geo.gridCrsWkt, 0, "", 4978};
        m_fromEcef = {"", 4978, geo.gridCrsWkt, 0};
        GdalErrorScope errors;
        ensureGdalRegistered();
        const OGRSpatialReference grid = crsFromWkt(geo.gridCrsWkt, name);
        const TransformPtr toGeographic = makeTransform(grid, crsFromEpsg(4326));
        double lon = geo.originInGrid.x;
        double lat = geo.originInGrid.y;
        if (!toGeographic->Transform(1, &lon, &lat)) {
            throw Error(ErrorCode::InvalidValue,
                        "'" + name + "': its centre has no longitude and latitude");
        }
        m_origin = {lon, lat};
        m_originEcef = geodeticToEcef(lon, lat, 0.0);
        m_enuToEcef = eastNorthUpToEcef(lon, lat);
        const double phi = lat * 3.14159265358979323846 / 180.0;
        const double e2 = Wgs84::kFlattening * (2.0 - Wgs84::kFlattening);
        const double w = std::sqrt(1.0 - e2 * std::sin(phi) * std::sin(phi));
        const double meridional = Wgs84::kSemiMajorAxis * (1.0 - e2) / (w * w * w);
        const double normal = Wgs84::kSemiMajorAxis / w;
        m_radius = std::sqrt(meridional * normal);
        m_id = g_nextSchemeId++;

        std::vector<glm::dvec2> points = boundaryPoints(field, region);
        std::vector<double> x(points.size()), y(points.size()), z(points.size(), 0.0);
        for (std::size_t k = 0; k < points.size(); ++k) {
            const glm::dvec2 g = m_grid.toGrid(points[k]);
            x[k] = g.x;
            y[k] = g.y;
        }
        OGRCoordinateTransformation& t = threadTransform(m_id * 2, m_toEcef);
        if (!t.Transform(int(points.size()), x.data(), y.data(), z.data())) {
            throw Error(ErrorCode::InvalidValue,
                        "'" + name + "': its extent cannot be placed on WGS84");
        }
        for (std::size_t k = 0; k < points.size(); ++k) {
            const glm::dvec3 enu =
                glm::transpose(m_enuToEcef) * (glm::dvec3(x[k], y[k], z[k]) - m_originEcef);
            points[k] = {enu.x, enu.y};
        }
        m_data = boundsOf(points);
        m_root = m_data;
    }

    void toWorld(std::span<const glm::dvec2> scheme, std::span<glm::dvec2> world) const override {
        const std::size_t n = scheme.size();
        std::vector<double> x(n), y(n), z(n);
        for (std::size_t k = 0; k < n; ++k) {
            const glm::dvec3 ecef =
                m_originEcef +
                m_enuToEcef * glm::dvec3(scheme[k].x, scheme[k].y, ground(scheme[k]));
            x[k] = ecef.x;
            y[k] = ecef.y;
            z[k] = ecef.z;
        }
        std::vector<int> ok(n, 0);
        GdalErrorScope quiet; // points off the projection's domain fail one by one, in `ok`
        OGRCoordinateTransformation& t = threadTransform(m_id * 2 + 1, m_fromEcef);
        t.Transform(int(n), x.data(), y.data(), z.data(), ok.data());
        for (std::size_t k = 0; k < n; ++k) {
            world[k] = ok[k] != 0 ? m_grid.toWorld(x[k], y[k]) : glm::dvec2(kNaN);
        }
    }
    glm::dvec3 outputPosition(const glm::dvec2& p, double h) const override {
        return {p.x, p.y, ground(p) + h};
    }
    bool originOnGlobe(glm::dvec2& longitudeLatitude) const override {
        longitudeLatitude = m_origin;
        return true;
    }
    double metresPerUnit() const override { return 1.0; }

private:
    // Up coordinate of the ground (height 0) below scheme point p.
    double ground(const glm::dvec2& p) const {
        const double d2 = p.x * p.x + p.y * p.y;
        return std::sqrt(std::max(0.0, m_radius * m_radius - d2)) - m_radius;
    }

    GridFrame m_grid;
    TransformRecipe m_toEcef;
    TransformRecipe m_fromEcef;
    glm::dvec2 m_origin{0.0};
    glm::dvec3 m_originEcef{0.0};
    glm::dmat3 m_enuToEcef{1.0};
    double m_radius = Wgs84::kSemiMajorAxis;
    unsigned long long m_id = 0;
};

// quantized-mesh's geodetic scheme: longitude and latitude in degrees on WGS84.
class GeodeticScheme final : public TileScheme {
public:
    GeodeticScheme(const FieldFrame& field, const SampleRegion& region, const std::string& name) {
        m_region = region;
        if (!field.georeference()) {
            throw Error(ErrorCode::InvalidValue,
                        "tiles: " + name +
                            " is a plain image without a place on the globe; quantized-mesh "
                            "needs a georeferenced raster (GeoTIFF, COG, .hgt, ...), or use "
                            "--format 3dtiles");
        }
        const Georeference& geo = *field.georeference();
        m_rootColumns = 2;
        m_root = {-180.0, -90.0, 180.0, 90.0};
        m_grid = {geo.originInGrid, geo.gridUnitMetres};
        m_fromGeographic = {"", 4326, geo.gridCrsWkt, 0};
        m_id = g_nextSchemeId++;
        GdalErrorScope errors;
        ensureGdalRegistered();
        const OGRSpatialReference grid = crsFromWkt(geo.gridCrsWkt, name);
        const TransformPtr toGeographic = makeTransform(grid, crsFromEpsg(4326));
        std::vector<glm::dvec2> points = boundaryPoints(field, region);
        std::vector<double> x(points.size()), y(points.size());
        for (std::size_t k = 0; k < points.size(); ++k) {
            const glm::dvec2 g = m_grid.toGrid(points[k]);
            x[k] = g.x;
            y[k] = g.y;
        }
        if (!toGeographic->Transform(int(points.size()), x.data(), y.data())) {
            throw Error(ErrorCode::InvalidValue,
                        "'" + name + "': its extent has no longitude and latitude");
        }
        for (std::size_t k = 0; k < points.size(); ++k) {
            points[k] = {x[k], y[k]};
        }
        m_data = boundsOf(points);
    }

    void toWorld(std::span<const glm::dvec2> scheme, std::span<glm::dvec2> world) const override {
        const std::size_t n = scheme.size();
        std::vector<double> x(n), y(n);
        for (std::size_t k = 0; k < n; ++k) {
            x[k] = scheme[k].x;
            y[k] = scheme[k].y;
        }
        std::vector<int> ok(n, 0);
        GdalErrorScope quiet; // points off the projection's domain fail one by one, in `ok`
        OGRCoordinateTransformation& t = threadTransform(m_id * 2, m_fromGeographic);
        t.Transform(int(n), x.data(), y.data(), nullptr, ok.data());
        for (std::size_t k = 0; k < n; ++k) {
            world[k] = ok[k] != 0 ? m_grid.toWorld(x[k], y[k]) : glm::dvec2(kNaN);
        }
    }
    glm::dvec3 outputPosition(const glm::dvec2& p, double h) const override {
        return {p.x, p.y, h};
    }
    bool originOnGlobe(glm::dvec2&) const override { return false; }
    double metresPerUnit() const override {
        return Wgs84::kSemiMajorAxis * 3.14159265358979323846 / 180.0;
    }

private:
    GridFrame m_grid;
    TransformRecipe m_fromGeographic;
    unsigned long long m_id = 0;
};

} // namespace

SampleRegion SampleRegion::whole(const FieldFrame& field) {
    return {0, 0, field.height() - 1, field.width() - 1};
}

std::unique_ptr<TileScheme> TileScheme::localFrame(const FieldFrame& field,
                                                   const SampleRegion& region) {
    if (field.georeference() && !field.georeference()->gridCrsWkt.empty()) {
        return std::make_unique<GlobeLocalScheme>(field, region, "the heightfield");
    }
    return std::make_unique<PlainLocalScheme>(field, region);
}

std::unique_ptr<TileScheme>
TileScheme::geodetic(const FieldFrame& field, const SampleRegion& region, const std::string& name) {
    return std::make_unique<GeodeticScheme>(field, region, name);
}

SchemeRect TileScheme::tileRect(const TileId& id) const {
    const double columns = double(m_rootColumns) * std::ldexp(1.0, id.level);
    const double rows = std::ldexp(1.0, id.level);
    // Each side from its own index by the same expression, so a neighbour's side is equal.
    auto along = [](double lo, double hi, double k, double n) {
        const double t = k / n;
        return (1.0 - t) * lo + t * hi;
    };
    return {along(m_root.west, m_root.east, id.x, columns),
            along(m_root.south, m_root.north, id.y, rows),
            along(m_root.west, m_root.east, id.x + 1.0, columns),
            along(m_root.south, m_root.north, id.y + 1.0, rows)};
}

TileScheme::TileRange TileScheme::tilesOverData(int level) const {
    const int columns = m_rootColumns << level;
    const int rows = 1 << level;
    auto index = [](double v, double lo, double size, int n) {
        return std::clamp(int(std::floor((v - lo) / size * n)), 0, n - 1);
    };
    TileRange r;
    r.x0 = index(m_data.west, m_root.west, m_root.width(), columns);
    r.x1 = index(m_data.east, m_root.west, m_root.width(), columns);
    r.y0 = index(m_data.south, m_root.south, m_root.height(), rows);
    r.y1 = index(m_data.north, m_root.south, m_root.height(), rows);
    return r;
}

} // namespace terrain::detail
