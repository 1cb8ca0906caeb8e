// Compares what a third-party decoder read from quantized-mesh tiles (decode_quantized_mesh.mjs's
// JSON) with the DEM they were made from: every vertex over the data must lie at the DEM's height
// there within the tile's quantization steps: its height range / 32767, and the slope times half
// a horizontal step (u and v are quantized too, so a vertex is read back up to that far from
// where it was sampled), and a centimetre for the bilinear sampling. Vertices off the data lie
// on the ellipsoid (height 0).
//
// Usage: check_decoded_heights DECODED.json DEM.tif
// Prints a summary; exits 1 on a vertex off its height, 2 on bad arguments or files.
#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>

#include <gdal_priv.h>
#include <nlohmann/json.hpp>
#include <ogr_spatialref.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: check_decoded_heights DECODED.json DEM.tif\n");
        return 2;
    }
    try {
        std::ifstream in(argv[1]);
        const nlohmann::json decoded = nlohmann::json::parse(in);
        const terrain::Heightfield field = terrain::Heightfield::load(argv[2]);
        const terrain::Georeference& geo = field.georeference().value();
        GDALAllRegister();
        CPLPushErrorHandler(CPLQuietErrorHandler); // points far off the UTM zone fail, one by one
        OGRSpatialReference wgs84;
        wgs84.importFromEPSG(4326);
        wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        OGRSpatialReference grid;
        grid.importFromWkt(geo.gridCrsWkt.c_str());
        grid.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        const std::unique_ptr<OGRCoordinateTransformation> toGrid(
            OGRCreateCoordinateTransformation(&wgs84, &grid));
        const auto tiles = decoded.is_array() ? decoded : decoded.at("tiles");
        std::size_t checked = 0;
        std::size_t ground = 0;
        std::size_t bad = 0;
        double worst = 0.0;
        for (const auto& tile : tiles) {
            const auto& header = tile.at("header");
            const double step =
                (double(header.at("maxHeight")) - double(header.at("minHeight"))) / 32767.0;
            const double metresPerDegree = 111320.0;
            const double latitude = 0.5 * (double(tile.at("south")) + double(tile.at("north")));
            const double across =
                std::max((double(tile.at("east")) - double(tile.at("west"))) * metresPerDegree *
                             std::cos(latitude * 3.14159265358979 / 180.0),
                         (double(tile.at("north")) - double(tile.at("south"))) * metresPerDegree);
            const double horizontalStep = 0.5 * across / 32767.0;
            for (const auto& v : tile.at("vertices")) {
                double x = v.at(0);
                double y = v.at(1);
                const double h = v.at(2);
                if (!toGrid->Transform(1, &x, &y)) {
                    continue;
                }
                const float wx = float((x - geo.originInGrid.x) * geo.gridUnitMetres);
                const float wz = float(-(y - geo.originInGrid.y) * geo.gridUnitMetres);
                const glm::vec2 s = field.sampleAt(wx, wz);
                // Within a horizontal step of the data's edge a vertex may have been sampled
                // on either side of it: it may be the DEM's or the ground's.
                const double margin = horizontalStep / double(field.spacing().x) + 1e-3;
                auto within = [&](double m) {
                    return s.x >= -m && s.y >= -m && s.x <= field.width() - 1 + m &&
                           s.y <= field.height() - 1 + m;
                };
                const bool inside = within(-margin);
                const bool edge = !inside && within(margin);
                // The DEM's range over the box a vertex may have come from (u and v are read
                // back up to half a step from where it was sampled), widened by the height step
                // and a centimetre.
                double lo = 0.0;
                double hi = 0.0;
                if (inside || edge) {
                    lo = 1e30;
                    hi = -1e30;
                    const auto d = float(horizontalStep);
                    for (const float dx : {-d, 0.0f, d}) {
                        for (const float dz : {-d, 0.0f, d}) {
                            const double there = field.heightAt(wx + dx, wz + dz);
                            lo = std::min(lo, there);
                            hi = std::max(hi, there);
                        }
                    }
                }
                const double allowed = step + 0.01;
                auto distance = [&](double a, double b) {
                    return h < a ? a - h : (h > b ? h - b : 0.0);
                };
                double error = distance(lo, hi);
                if (edge) {
                    error = std::min(error, std::abs(h)); // or the ground beyond the edge
                }
                const double expected = 0.5 * (lo + hi);
                (inside ? checked : ground) += 1;
                worst = std::max(worst, error / allowed);
                if (error > allowed) {
                    if (++bad <= 10) {
                        std::fprintf(stderr,
                                     "tile %d/%d/%d: vertex (%.7f, %.7f) at %.3f m, the DEM "
                                     "has %.3f m there (allowed %.3f)\n",
                                     int(tile.at("z")), int(tile.at("x")), int(tile.at("y")),
                                     double(v.at(0)), double(v.at(1)), h, expected, allowed);
                    }
                }
            }
        }
        std::printf("check_decoded_heights: %zu tiles, %zu vertices over the data, %zu on the "
                    "ground beyond; worst error %.2f of the allowance; %zu off\n",
                    tiles.size(), checked, ground, worst, bad);
        return bad == 0 && checked > 0 ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "check_decoded_heights: %s\n", e.what());
        return 2;
    }
}
