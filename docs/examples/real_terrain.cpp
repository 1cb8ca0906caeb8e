// Real elevation data: a georeferenced raster through the heightfield source seam, its world
// frame in metres, holes, and where it sits on the Earth.

#include "ExampleCheck.hpp"

#include <terrain/Georeference.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/HeightfieldSource.hpp>
#include <terrain/SceneDesc.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>

namespace {

// An ESRI ASCII grid: text GDAL reads, with a geotransform (30 m cells) and a nodata value.
void writeAsciiGrid(const char* path) {
    std::ofstream out(path);
    out << "ncols 4\nnrows 3\nxllcorner 500000\nyllcorner 4100000\ncellsize 30\n"
           "NODATA_value -9999\n"
           "10 12 14 16\n"
           "11 -9999 15 17\n"
           "12 14 16 18\n";
}

} // namespace

int main() {
    writeAsciiGrid("dem.asc");
    // [real-terrain]
    // The source seam: GDAL reads a raster with a geotransform or a CRS, OpenImageIO a picture.
    const auto source = terrain::HeightfieldSource::open("dem.asc");
    const terrain::HeightfieldSourceInfo& info = source->info(); // 4 x 3, 30 m x 30 m

    // Metres, +x east, +z south, the origin at the centre of the extent.
    const terrain::Heightfield dem = terrain::Heightfield::load("dem.asc");
    const glm::vec2 spacing = dem.spacing();   // (30, 30)
    const glm::vec3 west = dem.worldMin();     // (-45, 10, -30): the north-west corner
    const bool hole = dem.isHole(1, 1);        // the nodata sample
    const std::size_t holes = dem.holeCount(); // 1: no triangle touches it

    // Where the origin is in the file's coordinates (easting, northing).
    const terrain::Georeference& geo = *dem.georeference();
    const glm::dvec2 origin = geo.originInSource; // (500060, 4100045)
    // [real-terrain]
    example::check(info.width == 4 && info.height == 3 && info.spacing.x == 30.0,
                   "the source's header gives size and spacing");
    example::check(spacing.x == 30.0f && spacing.y == 30.0f, "spacing in metres");
    example::check(west.x == -45.0f && west.z == -30.0f && west.y == 10.0f,
                   "the origin is the centre of the extent");
    example::check(hole && holes == 1, "nodata is a hole");
    example::check(std::abs(origin.x - 500060.0) < 1e-6 && std::abs(origin.y - 4100045.0) < 1e-6,
                   "the origin in source coordinates");

    // [fitted]
    terrain::SceneDesc desc;
    desc.terrain.heightmap = "dem.asc";
    desc.camera.maxSpeed = 40.0f; // given: kept
    // Everything else the island's scale set follows this terrain (90 m wide, not 12.8 units).
    const terrain::SceneDesc fitted = desc.fittedTo(dem);
    const float fogStart = fitted.weather.distanceFog.start; // 20 * 90 / 12.8
    const float seaLevel = fitted.water.level;                // 0: georeferenced
    const bool kept = fitted.camera.maxSpeed == 40.0f;
    // [fitted]
    example::check(!desc.weather.distanceFog.start.given() && fitted.camera.position.given(),
                   "a fitted desc has every value resolved");
    example::check(std::abs(fogStart - 20.0f * 90.0f / 12.8f) < 1e-3f, "distances scale");
    example::check(seaLevel == 0.0f && kept, "sea level 0; given values stay");
    std::printf("real terrain: ok\n");
    return 0;
}
