#include <terrain/Error.hpp>
#include <terrain/HeightTileSource.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/Log.hpp>
#include <terrain/TileExport.hpp>

#include "export/FieldFrame.hpp"
#include "export/TileFormat.hpp"
#include "export/TileOutput.hpp"
#include "export/TileSamples.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

namespace terrain {
namespace {

// The pieces of the export this file puts together (export/Tile*.hpp, core/Tile*.hpp).
using detail::FieldFrame;
using detail::GridPoint;
using detail::inShard;
using detail::placeTileGrid;
using detail::SampleRegion;
using detail::sampleTileHeights;
using detail::TileContent;
using detail::TileFile;
using detail::TileFormat;
using detail::TileGrid;
using detail::TileId;
using detail::TileIndexInputs;
using detail::TileMesh;
using detail::TileOutput;
using detail::TilePyramidPlan;
using detail::TileSamples;
using detail::TileScheme;

namespace fs = std::filesystem;

// The desc's sample rectangle, checked against the field.
SampleRegion regionOf(const FieldFrame& field, const TileExportDesc& desc) {
    SampleRegion r;
    r.i0 = desc.firstRow;
    r.j0 = desc.firstColumn;
    r.i1 = desc.rows == 0 ? field.height() - 1 : desc.firstRow + desc.rows - 1;
    r.j1 = desc.columns == 0 ? field.width() - 1 : desc.firstColumn + desc.columns - 1;
    if (r.i1 > field.height() - 1 || r.j1 > field.width() - 1 || r.i1 - r.i0 < 1 ||
        r.j1 - r.j0 < 1) {
        throw Error(ErrorCode::InvalidValue,
                    "tiles.region: rows " + std::to_string(r.i0) + ".." + std::to_string(r.i1) +
                        ", columns " + std::to_string(r.j0) + ".." + std::to_string(r.j1) +
                        " do not lie inside the field's " + std::to_string(field.height()) + " x " +
                        std::to_string(field.width()) + " samples with at least 2 x 2 of them");
    }
    return r;
}

// Runs `work(k)` for k in [0, count) on `threads` threads (the caller's among them), calling
// `progress` from the caller's thread; the first exception stops the others and is rethrown.
template <typename Work>
void runParallel(std::size_t count, int threads, Work&& work,
                 const std::function<void(double)>& progress) {
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> done{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex errorMutex;
    auto loop = [&](bool reports) {
        for (;;) {
            const std::size_t k = next.fetch_add(1);
            if (k >= count || failed) {
                return;
            }
            try {
                work(k);
            } catch (...) {
                std::lock_guard<std::mutex> lock(errorMutex);
                if (!error) {
                    error = std::current_exception();
                }
                failed = true;
                return;
            }
            const std::size_t finished = ++done;
            if (reports && progress) {
                progress(double(finished) / double(std::max<std::size_t>(count, 1)));
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) {
        pool.emplace_back(loop, false);
    }
    loop(true);
    for (std::thread& t : pool) {
        t.join();
    }
    if (error) {
        std::rethrow_exception(error);
    }
}

// The samples a placed tile grid is made from (the field in memory, or a window of a tile
// source read for it).
using SamplesFor = std::function<TileSamples(const TileGrid& placed)>;

// The grid of tile `id`, sampled; `samples` receives what it was sampled from.
void sampledGrid(const TileScheme& scheme, const TileId& id, const SamplesFor& samplesFor,
                 TileGrid& grid, std::optional<TileSamples>& samples) {
    placeTileGrid(scheme, scheme.tileRect(id), TileExportDesc::kTileCells, grid);
    samples = samplesFor(grid);
    sampleTileHeights(scheme, *samples, grid);
}

TileExportStats writePyramid(TileOutput& output, const SamplesFor& samplesFor,
                             const TileExportDesc& desc, const TileScheme& scheme,
                             const TilePyramidPlan& plan, const TileFormat& format, int threads,
                             std::chrono::steady_clock::time_point start) {
    const fs::path& directory = output.directory();
    TileExportStats stats;
    stats.maxLevel = plan.maxLevel;
    stats.finestLevel = plan.finestLevel;

    // Every tile's contents first, from its grid alone: what every shard agrees on, what the
    // index and quantized-mesh's child availability are made of.
    TileIndexInputs inputs;
    inputs.plan = &plan;
    inputs.contents.resize(plan.tiles.size());
    std::vector<double> lowest(plan.tiles.size(), std::numeric_limits<double>::max());
    std::vector<double> highest(plan.tiles.size(), std::numeric_limits<double>::lowest());
    runParallel(plan.tiles.size(), threads,
                [&](std::size_t k) {
                    thread_local TileGrid grid;
                    std::optional<TileSamples> samples;
                    sampledGrid(scheme, plan.tiles[k], samplesFor, grid, samples);
                    inputs.contents[k] = format.contentOf(grid);
                    for (std::size_t p = 0; p < grid.state.size(); ++p) {
                        if (grid.state[p] == GridPoint::Valid) {
                            lowest[k] = std::min(lowest[k], grid.height[p]);
                            highest[k] = std::max(highest[k], grid.height[p]);
                        }
                    }
                },
                {});
    for (std::size_t k = 0; k < plan.tiles.size(); ++k) {
        inputs.lowestHeight = std::min(inputs.lowestHeight, lowest[k]);
        inputs.highestHeight = std::max(inputs.highestHeight, highest[k]);
    }

    // This shard's tiles with content: sample, mesh, encode, write.
    std::vector<double> tileError(plan.tiles.size(), 0.0);
    std::vector<std::size_t> mine;
    std::vector<std::size_t> others;
    for (std::size_t k = 0; k < plan.tiles.size(); ++k) {
        const TileContent& content = inputs.contents[k];
        if (content.terrain || content.water) {
            (inShard(k, desc.shardIndex, desc.shardCount) ? mine : others).push_back(k);
        }
    }
    std::mutex statsMutex;
    auto buildTile = [&](std::size_t m) {
        thread_local TileGrid grid;
        thread_local TileMesh mesh;
        const std::size_t k = mine[m];
        const TileId id = plan.tiles[k];
        std::optional<TileSamples> samples;
        sampledGrid(scheme, id, samplesFor, grid, samples);
        meshTile(grid, scheme, *samples, format.meshOptions(plan, id.level), mesh);
        tileError[k] = mesh.measuredError;
        std::size_t bytes = 0;
        for (const TileFile& file : format.encode(id, grid, mesh, inputs.contents[k], inputs)) {
            bytes += output.write(file.path, file.bytes);
        }
        std::lock_guard<std::mutex> lock(statsMutex);
        stats.tiles += 1;
        stats.vertices += mesh.output.size();
        stats.triangles += mesh.indices.size() / 3;
        stats.bytes += bytes;
    };
    runParallel(mine.size(), threads, buildTile, desc.progress);

    // The other shards' tiles: the index is written only when every one is in place, with
    // their errors read back from their files.
    std::atomic<bool> missing{false};
    runParallel(others.size(), threads,
                [&](std::size_t m) {
                    const std::size_t k = others[m];
                    const TileId id = plan.tiles[k];
                    for (const fs::path& file : format.contentPaths(id, inputs.contents[k])) {
                        std::error_code exists;
                        if (!fs::is_regular_file(directory / file, exists)) {
                            missing = true;
                            return;
                        }
                    }
                    if (!missing) {
                        tileError[k] = format.measuredErrorOf(directory, id, inputs.contents[k]);
                    }
                },
                {});

    inputs.measuredError.assign(std::size_t(plan.maxLevel) + 1, 0.0);
    for (std::size_t k = 0; k < plan.tiles.size(); ++k) {
        double& level = inputs.measuredError[std::size_t(plan.tiles[k].level)];
        level = std::max(level, tileError[k]);
    }
    stats.measuredError = inputs.measuredError;
    stats.announcedError = format.announcedErrors(inputs);
    if (!missing) {
        for (const TileFile& file : format.index(inputs)) {
            stats.bytes += output.write(file.path, file.bytes);
        }
        stats.wroteIndex = true;
    } else {
        log(LogLevel::Info, "tiles: shard " + std::to_string(desc.shardIndex) + "/" +
                                std::to_string(desc.shardCount) +
                                " done; the index is left to the shard that finishes last");
    }
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

// What both entry points share once the field's frame and where its samples come from are
// known: the scheme, the plan, the format, then the files.
TileExportStats exportPyramid(const fs::path& directory, const FieldFrame& frame,
                              const SamplesFor& samplesFor, std::optional<std::size_t> holes,
                              const TileExportDesc& desc,
                              std::chrono::steady_clock::time_point start) {
    const bool quantized = desc.format == TileExportDesc::Format::QuantizedMesh;
    const SampleRegion region = regionOf(frame, desc);
    const std::unique_ptr<TileScheme> scheme =
        quantized ? TileScheme::geodetic(frame, region, "the heightfield")
                  : TileScheme::localFrame(frame, region);
    const TilePyramidPlan plan = planTilePyramid(*scheme, frame, desc);
    const std::unique_ptr<TileFormat> format = quantized
                                                   ? TileFormat::quantizedMesh(*scheme, desc)
                                                   : TileFormat::threeDTiles(*scheme, frame, desc);
    const int threads =
        desc.threads > 0 ? desc.threads : int(std::max(1u, std::thread::hardware_concurrency()));

    // Only now, with the options and the plan known good, is anything created.
    TileOutput output(directory, desc.syncToDisk);
    try {
        TileExportStats stats =
            writePyramid(output, samplesFor, desc, *scheme, plan, *format, threads, start);
        stats.holeSamples = holes;
        return stats;
    } catch (...) {
        output.rollback();
        throw;
    }
}

} // namespace

TileExportStats exportTiles(const fs::path& directory, const Heightfield& field,
                            const TileExportDesc& desc) {
    const auto start = std::chrono::steady_clock::now();
    desc.validate();
    if (field.empty()) {
        throw Error(ErrorCode::InvalidValue, "tiles: the heightfield is empty");
    }
    const FieldFrame frame(field);
    const SampleRegion region = regionOf(frame, desc);
    std::size_t holes = 0;
    if (field.holeCount() > 0) {
        for (int i = region.i0; i <= region.i1; ++i) {
            for (int j = region.j0; j <= region.j1; ++j) {
                holes += field.isHole(i, j) ? 1 : 0;
            }
        }
    }
    const SamplesFor whole = [&field](const TileGrid&) { return TileSamples(field); };
    return exportPyramid(directory, frame, whole, holes, desc, start);
}

TileExportStats exportTiles(const fs::path& directory, const HeightTileSource& source,
                            const TileExportDesc& desc) {
    const auto start = std::chrono::steady_clock::now();
    desc.validate();
    const FieldFrame frame(source.info());
    // Each tile reads the window of the level its grid needs, around its points.
    const SamplesFor window = [&source](const TileGrid& grid) {
        return tileSourceSamples(source, grid);
    };
    return exportPyramid(directory, frame, window, std::nullopt, desc, start);
}

} // namespace terrain
