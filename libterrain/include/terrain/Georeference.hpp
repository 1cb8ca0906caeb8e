#pragma once

#include <glm/vec2.hpp>

#include <array>
#include <string>

namespace terrain {

// Where a georeferenced heightfield sits on the Earth, so a GIS user can place its world frame
// (and an export of it) back. The world frame is metres, +x east, +y up, +z south, with its origin
// at the centre of the grid's extent at height 0.
//
// The grid is the source's own when the source CRS is projected (or has none); a source in a
// geographic CRS (degrees) is resampled into the UTM zone of its centre (UPS beyond 84 degrees),
// and the grid is that one.
struct Georeference {
    // The source CRS as WKT2, empty when the file has a geotransform but no CRS.
    std::string sourceCrsWkt{};
    // Its EPSG code where the file names one (0: unknown).
    int sourceEpsg = 0;
    // The source's geotransform as GDAL gives it: x = gt[0] + col * gt[1] + row * gt[2],
    // y = gt[3] + col * gt[4] + row * gt[5], at a pixel's top-left corner, in source CRS units.
    std::array<double, 6> sourceGeotransform{};
    // The world origin in source CRS coordinates (x or easting or longitude, y or northing or
    // latitude).
    glm::dvec2 originInSource{0.0};

    // The CRS of the grid the heightfield holds, as WKT2 (equal to the source's unless resampled).
    std::string gridCrsWkt{};
    int gridEpsg = 0;
    // The grid's geotransform in grid CRS units (north-up after any flip of the source's rows).
    std::array<double, 6> gridGeotransform{};
    // The world origin in grid CRS coordinates.
    glm::dvec2 originInGrid{0.0};
    // Metres per grid CRS unit along x and y (0.3048 for feet; 1 when there is no CRS).
    double gridUnitMetres = 1.0;
    // Metres per height unit of the file (1 unless the file says feet).
    double verticalUnitMetres = 1.0;
    // True when a geographic source was resampled into the grid CRS.
    bool resampled = false;
};

} // namespace terrain
