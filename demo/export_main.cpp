// terrain-export: argument parsing, input loading and the progress display; the export itself is
// the library's (terrain::exportGltf).
#include "ExportOptions.hpp"

#include <terrain/Error.hpp>
#include <terrain/GltfExport.hpp>
#include <terrain/HeightTileSource.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/SceneDesc.hpp>
#include <terrain/Terrain.hpp>
#include <terrain/TerrainMesh.hpp>
#include <terrain/TileExport.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <sstream>
#include <unistd.h>

namespace {

using Clock = std::chrono::steady_clock;

// A progress bar on stderr, only on a terminal and only once the export has run for a moment,
// so short exports and pipelines print nothing extra.
class ProgressBar {
public:
    ProgressBar()
        : m_enabled(::isatty(STDERR_FILENO) == 1)
        , m_start(Clock::now()) {}
    void update(double fraction) {
        if (!m_enabled || std::chrono::duration<double>(Clock::now() - m_start).count() < 0.5) {
            return;
        }
        const int width = 40;
        const int filled = int(std::lround(fraction * width));
        if (filled == m_last) {
            return;
        }
        m_last = filled;
        m_shown = true;
        std::fprintf(stderr, "\r[%.*s%*s] %3d%%", filled,
                     "########################################", width - filled, "",
                     int(std::lround(fraction * 100.0)));
        std::fflush(stderr);
    }
    void finish() {
        if (m_shown) {
            std::fprintf(stderr, "\r%60s\r", "");
            std::fflush(stderr);
        }
    }

private:
    bool m_enabled;
    bool m_shown = false;
    int m_last = -1;
    Clock::time_point m_start;
};

// Where a field's samples lie, whether it is loaded or read a tile at a time.
struct SampleGrid {
    int width = 0;
    int height = 0;
    glm::vec2 origin{0.0f};
    glm::vec2 spacing{1.0f};
    bool georeferenced = false;

    static SampleGrid of(const terrain::Heightfield& f) {
        return {f.width(), f.height(), f.origin(), f.spacing(), f.georeference().has_value()};
    }
    static SampleGrid of(const terrain::HeightTileSourceInfo& i) {
        return {i.width, i.height, i.origin, i.spacing, i.georeference.has_value()};
    }
};

terrain::TerrainMeshDesc regionOf(const demo::ExportOptions& o, const SampleGrid& f) {
    if (!o.region) {
        return {};
    }
    const auto& r = *o.region;
    auto sampleAt = [&f](float x, float z) { return (glm::vec2(x, z) - f.origin) / f.spacing; };
    const glm::vec2 a = sampleAt(r[0], r[1]);
    const glm::vec2 b = sampleAt(r[2], r[3]);
    const int j0 = int(std::lround(a.x));
    const int i0 = int(std::lround(a.y));
    const int j1 = int(std::lround(b.x));
    const int i1 = int(std::lround(b.y));
    if (j0 < 0 || i0 < 0 || j1 > f.width - 1 || i1 > f.height - 1 || j1 - j0 < 1 || i1 - i0 < 1) {
        const glm::vec2 lo = f.origin;
        const glm::vec2 hi = f.origin + f.spacing * glm::vec2(f.width - 1, f.height - 1);
        auto text = [](float v) {
            std::ostringstream out;
            out << v;
            return out.str();
        };
        throw terrain::Error("--region: the terrain spans x " + text(lo.x) + ".." + text(hi.x) +
                             ", z " + text(lo.y) + ".." + text(hi.y) +
                             "; the region must lie inside and cover at least one sample step");
    }
    return {.firstRow = i0, .firstColumn = j0, .rows = i1 - i0 + 1, .columns = j1 - j0 + 1};
}

// --tiles: the pyramid of the whole field (`write` runs the export, from the field in memory or
// from its tile source); prints one line of totals.
void exportTilePyramid(
    const demo::ExportOptions& options, const terrain::SceneDesc& scene, const SampleGrid& field,
    const std::function<terrain::TileExportStats(const terrain::TileExportDesc&)>& write,
    ProgressBar& bar) {
    terrain::TileExportDesc desc = demo::tileExportDescFor(options);
    desc.scene = scene;
    const terrain::TerrainMeshDesc region = regionOf(options, field);
    desc.firstRow = region.firstRow;
    desc.firstColumn = region.firstColumn;
    desc.rows = region.rows;
    desc.columns = region.columns;
    desc.progress = [&bar](double f) { bar.update(f); };
    if (desc.format == terrain::TileExportDesc::Format::QuantizedMesh && !field.georeferenced) {
        const std::string source = scene.terrain.heightmap.empty()
                                       ? std::string("the procedural island")
                                       : "'" + scene.terrain.heightmap.string() + "'";
        throw terrain::Error(terrain::ErrorCode::InvalidValue,
                             "--format quantized-mesh: " + source +
                                 " is a plain image without a place on the globe; it needs a "
                                 "georeferenced raster (GeoTIFF, COG, .hgt, ...), or use "
                                 "--format 3dtiles");
    }
    const terrain::TileExportStats stats = write(desc);
    bar.finish();
    // The level whose measured error comes closest to (or goes past) what it announces.
    double ratio = 0.0;
    int level = 0;
    for (std::size_t l = 0; l < stats.measuredError.size(); ++l) {
        const double r = stats.measuredError[l] / stats.announcedError[l];
        if (r > ratio) {
            ratio = r;
            level = int(l);
        }
    }
    const std::string holes =
        stats.holeSamples ? std::to_string(*stats.holeSamples) + " hole samples, " : "";
    std::printf("terrain-export: wrote %zu tiles (levels 0..%d) to %s: %zu vertices, %zu "
                "triangles, %s%zu bytes%s, %.2f s; largest error %.3g m of "
                "%.3g m announced (level %d)\n",
                stats.tiles, stats.maxLevel, options.tiles.string().c_str(), stats.vertices,
                stats.triangles, holes.c_str(), stats.bytes,
                stats.wroteIndex ? "" : " (index left to the last shard)", stats.seconds,
                stats.measuredError.empty() ? 0.0 : stats.measuredError[std::size_t(level)],
                stats.announcedError.empty() ? 0.0 : stats.announcedError[std::size_t(level)],
                level);
}

} // namespace

int main(int argc, char** argv) {
    const auto start = Clock::now();
    demo::ExportOptions options;
    try {
        options = demo::parseExportOptions(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const terrain::Error& error) {
        std::fprintf(stderr, "terrain-export: %s\n", error.what());
        return 2;
    }
    if (options.help) {
        std::fputs(demo::exportUsage().c_str(), stdout);
        return 0;
    }
    ProgressBar bar;
    try {
        terrain::GltfExportDesc desc;
        desc.scene = demo::sceneDescFor(options.scene);
        desc.scene.validate();
        const terrain::TerrainDesc& t = desc.scene.terrain;
        if (!options.tiles.empty() && t.streaming.enabled) {
            // A raster bigger than memory: the tiles read it a window at a time. The scene is
            // fitted to the resident levels' coarse copy, as the viewer's streamed terrain is.
            desc.scene = desc.scene.fittedTo(terrain::Terrain::loadHeightfield(t));
            const std::unique_ptr<terrain::HeightTileSource> source =
                t.heightmap.empty()
                    ? terrain::HeightTileSource::island(t.island, t.streaming.tileSize)
                    : terrain::HeightTileSource::open(t.heightmap, t.heightfield,
                                                      t.streaming.tileSize);
            exportTilePyramid(
                options, desc.scene, SampleGrid::of(source->info()),
                [&](const terrain::TileExportDesc& d) {
                    return terrain::exportTiles(options.tiles, *source, d);
                },
                bar);
            return 0;
        }
        const terrain::Heightfield field =
            t.heightmap.empty() ? terrain::generateIsland(t.island)
                                : terrain::Heightfield::load(t.heightmap, t.heightfield);
        // The water's extent and level follow the terrain as in the viewer.
        desc.scene = desc.scene.fittedTo(field);
        if (!options.tiles.empty()) {
            exportTilePyramid(
                options, desc.scene, SampleGrid::of(field),
                [&](const terrain::TileExportDesc& d) {
                    return terrain::exportTiles(options.tiles, field, d);
                },
                bar);
            return 0;
        }
        const terrain::TerrainMesh mesh(field, regionOf(options, SampleGrid::of(field)));
        desc.water = options.water;
        desc.time = options.time;
        desc.lodLevel = options.lod;
        desc.maxError = options.maxError;
        desc.maxTriangles = options.maxTriangles;
        desc.quantize = options.quantize;
        desc.compression = options.compress ? terrain::GltfExportDesc::Compression::Meshopt
                                            : terrain::GltfExportDesc::Compression::None;
        desc.textures = options.textures;
        desc.syncToDisk = options.sync;
        desc.progress = [&bar](double f) { bar.update(f); };
        const terrain::GltfExportStats stats = terrain::exportGltf(options.out, mesh, desc);
        bar.finish();
        const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
        std::printf("terrain-export: wrote %s: %zu vertices, %zu triangles, %zu hole samples, %zu "
                    "bytes, %.2f s\n",
                    options.out.string().c_str(), stats.vertices, stats.triangles,
                    stats.holeSamples, stats.bytes, seconds);
        return 0;
    } catch (const terrain::Error& error) {
        bar.finish();
        std::fprintf(stderr, "terrain-export: %s\n", error.what());
        return 2;
    } catch (const std::bad_alloc&) {
        bar.finish();
        std::fprintf(stderr, "terrain-export: out of memory; try --lod, --region or --quantize\n");
        return 2;
    }
}
