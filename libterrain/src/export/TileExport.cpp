#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/Log.hpp>
#include <terrain/TileExport.hpp>

#include "export/TileFormat.hpp"
#include "export/TileOutput.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <fstream>
#include <mutex>
#include <thread>

namespace terrain {
namespace {

using namespace detail;
namespace fs = std::filesystem;

// The desc's sample rectangle, checked against the field.
SampleRegion regionOf(const Heightfield& field, const TileExportDesc& desc) {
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

TileExportStats writePyramid(TileOutput& output, const Heightfield& field,
                             const TileExportDesc& desc, const TileScheme& scheme,
                             const TilePyramidPlan& plan, const TileFormat& format, int threads,
                             std::chrono::steady_clock::time_point start) {
    const fs::path& directory = output.directory();
    TileExportStats stats;
    stats.maxLevel = plan.maxLevel;
    stats.finestLevel = plan.finestLevel;
    const SampleRegion& region = scheme.region();
    if (field.holeCount() > 0) {
        for (int i = region.i0; i <= region.i1; ++i) {
            for (int j = region.j0; j <= region.j1; ++j) {
                stats.holeSamples += field.isHole(i, j) ? 1 : 0;
            }
        }
    }

    // Every tile's contents first, from its grid alone: what every shard agrees on, what the
    // index and quantized-mesh's child availability are made of.
    TileIndexInputs inputs;
    inputs.plan = &plan;
    inputs.contents.resize(plan.tiles.size());
    runParallel(plan.tiles.size(), threads,
                [&](std::size_t k) {
                    thread_local TileGrid grid;
                    const TileId id = plan.tiles[k];
                    sampleTileGrid(scheme, field, scheme.tileRect(id), TileExportDesc::kTileCells,
                                   grid);
                    inputs.contents[k] = format.contentOf(grid);
                },
                {});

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
        sampleTileGrid(scheme, field, scheme.tileRect(id), TileExportDesc::kTileCells, grid);
        meshTile(grid, scheme, field, format.meshOptions(plan, id.level), mesh);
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

} // namespace

TileExportStats exportTiles(const fs::path& directory, const Heightfield& field,
                            const TileExportDesc& desc) {
    const auto start = std::chrono::steady_clock::now();
    desc.validate();
    if (field.empty()) {
        throw Error(ErrorCode::InvalidValue, "tiles: the heightfield is empty");
    }
    const bool quantized = desc.format == TileExportDesc::Format::QuantizedMesh;
    const SampleRegion region = regionOf(field, desc);
    const std::unique_ptr<TileScheme> scheme =
        quantized ? TileScheme::geodetic(field, region, "the heightfield")
                  : TileScheme::localFrame(field, region);
    const TilePyramidPlan plan = planTilePyramid(*scheme, field, desc);
    const std::unique_ptr<TileFormat> format = quantized
                                                   ? TileFormat::quantizedMesh(*scheme, desc)
                                                   : TileFormat::threeDTiles(*scheme, field, desc);
    const int threads =
        desc.threads > 0 ? desc.threads : int(std::max(1u, std::thread::hardware_concurrency()));

    // Only now, with the options and the plan known good, is anything created.
    TileOutput output(directory, desc.syncToDisk);
    try {
        return writePyramid(output, field, desc, *scheme, plan, *format, threads, start);
    } catch (...) {
        output.rollback();
        throw;
    }
}

} // namespace terrain
