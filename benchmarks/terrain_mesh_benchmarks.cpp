// Terrain core benchmarks: mesh build against a memcpy of the same output bytes and against the
// reference's non-indexed push_back build; normals alone; CDLOD selection on an 8193^2 field.

#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/LodQuadtree.hpp>
#include <terrain/TerrainMesh.hpp>

#include "core/HeightDifferences.hpp"
#include "core/MeshKernels.hpp"

#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <malloc.h>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace {

using namespace terrain;

// One field per size for the whole run: the reference-sized island resampled to size^2 over the
// same 12.8 world units (generating 67M samples of noise would dominate the run).
const Heightfield& fieldOfSize(int size) {
    static std::map<int, std::unique_ptr<Heightfield>> cache;
    auto& slot = cache[size];
    if (!slot) {
        static const Heightfield base = generateIsland({.seed = 1, .width = 1025});
        std::vector<float> samples(std::size_t(size) * std::size_t(size));
        const float toBase = float(base.width() - 1) / float(size - 1);
        for (int i = 0; i < size; ++i) {
            for (int j = 0; j < size; ++j) {
                samples[std::size_t(i) * std::size_t(size) + std::size_t(j)] =
                    base.heightAtSample(float(j) * toBase, float(i) * toBase);
            }
        }
        slot = std::make_unique<Heightfield>(Heightfield::fromSamples(
            size, size, std::move(samples), {.horizontalScale = 12.8f / float(size - 1)}));
    }
    return *slot;
}

std::size_t meshBytes(int size) {
    const std::size_t n = std::size_t(size);
    return n * n * sizeof(TerrainVertex) + (n - 1) * (n - 1) * 6 * sizeof(std::uint32_t);
}

// The library's build into reused storage (what a renderer re-meshing edited terrain does).
void BM_MeshBuild(benchmark::State& state, int threads) {
    const int size = int(state.range(0));
    const Heightfield& field = fieldOfSize(size);
    TerrainMesh mesh(field, {.threads = threads});
    for (auto _ : state) {
        mesh.rebuild(field, {.threads = threads});
        benchmark::DoNotOptimize(mesh.vertices().data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(mesh.vertexCount()));
    state.SetBytesProcessed(state.iterations() * std::int64_t(mesh.sizeInBytes()));
}
BENCHMARK_CAPTURE(BM_MeshBuild, auto_threads, 0)
    ->Arg(257)
    ->Arg(1025)
    ->Arg(4097)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// A fresh mesh each time (what terrain-export does once): its storage is new memory, so the cost
// of first writing it (page faults) counts; the heap is trimmed first, as a fresh process has it.
void BM_MeshFirstBuild(benchmark::State& state) {
    const int size = int(state.range(0));
    const Heightfield& field = fieldOfSize(size);
    std::optional<TerrainMesh> mesh;
    for (auto _ : state) {
        state.PauseTiming();
        mesh.reset();
        malloc_trim(0);
        state.ResumeTiming();
        mesh.emplace(field);
        benchmark::DoNotOptimize(mesh->vertices().data());
    }
    state.SetItemsProcessed(state.iterations() *
                            std::int64_t(std::size_t(size) * std::size_t(size)));
}
BENCHMARK(BM_MeshFirstBuild)
    ->Arg(4097)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

BENCHMARK_CAPTURE(BM_MeshBuild, one_thread, 1)
    ->Arg(257)
    ->Arg(1025)
    ->Arg(4097)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Bandwidth baseline: copying exactly the mesh's output bytes between two warm buffers.
void BM_MemcpyMeshBytes(benchmark::State& state) {
    const std::size_t bytes = meshBytes(int(state.range(0)));
    std::vector<char> src(bytes, 1);
    std::vector<char> dst(bytes, 0);
    for (auto _ : state) {
        std::memcpy(dst.data(), src.data(), bytes);
        benchmark::DoNotOptimize(dst.data());
        benchmark::ClobberMemory();
    }
    const std::size_t n = std::size_t(state.range(0));
    state.SetItemsProcessed(state.iterations() * std::int64_t(n * n));
    state.SetBytesProcessed(state.iterations() * std::int64_t(bytes));
}
BENCHMARK(BM_MemcpyMeshBytes)
    ->Arg(257)
    ->Arg(1025)
    ->Arg(4097)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Normals alone (12 bytes per vertex), single thread.
void BM_Normals(benchmark::State& state) {
    const int size = int(state.range(0));
    const Heightfield& field = fieldOfSize(size);
    std::vector<float> normals(std::size_t(size) * std::size_t(size) * 3);
    const detail::GridRegion region{0, 0, size, size};
    for (auto _ : state) {
        detail::writeNormalRows(field, region, 0, size, normals.data());
        benchmark::DoNotOptimize(normals.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(size) * size);
    state.SetBytesProcessed(state.iterations() * std::int64_t(normals.size() * sizeof(float)));
}
BENCHMARK(BM_Normals)->Arg(1025)->Arg(4097)->Unit(benchmark::kMillisecond)->UseRealTime();

// The fragment normals' height differences (core/HeightDifferences), made at start while the
// GL thread uploads the heights: output into fresh memory each time, as at start.
void BM_HeightDifferences(benchmark::State& state) {
    const int size = int(state.range(0));
    const Heightfield& field = fieldOfSize(size);
    for (auto _ : state) {
        detail::HeightDifferences d = detail::heightDifferences(field);
        benchmark::DoNotOptimize(d.texels.get());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(size) * size);
}
BENCHMARK(BM_HeightDifferences)->Arg(4097)->Unit(benchmark::kMillisecond)->UseRealTime();

// Its floor: writing as many bytes (4 a sample) into fresh memory, page faults included.
void BM_FreshWriteOfHeightDifferenceBytes(benchmark::State& state) {
    const std::size_t count = std::size_t(state.range(0)) * std::size_t(state.range(0)) * 2;
    for (auto _ : state) {
        std::unique_ptr<std::int16_t[]> texels(new std::int16_t[count]);
        std::memset(texels.get(), 1, count * sizeof(std::int16_t));
        benchmark::DoNotOptimize(texels.get());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(0));
}
BENCHMARK(BM_FreshWriteOfHeightDifferenceBytes)
    ->Arg(4097)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The reference engine's build: 6 vertices per quad (no index buffer), position + normal + uv,
// appended with push_back into vectors that start empty, a face normal per triangle.
void BM_ReferenceNonIndexed(benchmark::State& state) {
    const int size = int(state.range(0));
    const Heightfield& field = fieldOfSize(size);
    std::size_t bytes = 0;
    for (auto _ : state) {
        std::vector<float> positions;
        std::vector<float> normals;
        std::vector<float> uvs;
        auto put = [&](int i, int j, const glm::vec3& n) {
            const glm::vec3 p = field.position(i, j);
            positions.push_back(p.x);
            positions.push_back(p.y);
            positions.push_back(p.z);
            normals.push_back(n.x);
            normals.push_back(n.y);
            normals.push_back(n.z);
            const glm::vec2 uv = field.uv(i, j);
            uvs.push_back(uv.x);
            uvs.push_back(uv.y);
        };
        for (int i = 0; i + 1 < size; ++i) {
            for (int j = 0; j + 1 < size; ++j) {
                const glm::vec3 a = field.position(i, j);
                const glm::vec3 b = field.position(i, j + 1);
                const glm::vec3 c = field.position(i + 1, j);
                const glm::vec3 d = field.position(i + 1, j + 1);
                const glm::vec3 n1 = glm::normalize(glm::cross(c - a, b - a));
                const glm::vec3 n2 = glm::normalize(glm::cross(c - b, d - b));
                put(i, j, n1);
                put(i + 1, j, n1);
                put(i, j + 1, n1);
                put(i, j + 1, n2);
                put(i + 1, j, n2);
                put(i + 1, j + 1, n2);
            }
        }
        bytes = (positions.size() + normals.size() + uvs.size()) * sizeof(float);
        benchmark::DoNotOptimize(positions.data());
        benchmark::DoNotOptimize(normals.data());
        benchmark::DoNotOptimize(uvs.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(size) * size);
    state.SetBytesProcessed(state.iterations() * std::int64_t(bytes));
    state.counters["output_MB"] = double(bytes) / 1e6;
}
BENCHMARK(BM_ReferenceNonIndexed)->Arg(257)->Arg(1025)->Unit(benchmark::kMillisecond);
// The library's build at the same sizes on one thread, for the ratio against the reference.
// (BM_MeshBuild/one_thread above.)

// CDLOD selection + frustum culling on an 8193^2 field at a few camera poses.
void BM_LodSelect(benchmark::State& state) {
    struct Pose {
        glm::vec3 eye;
        glm::vec3 target;
    };
    static const Pose poses[] = {
        {{-3.0f, 3.0f, -3.0f}, {6.4f, 0.0f, 6.4f}}, // the reference camera
        {{6.0f, 1.2f, 5.0f}, {12.0f, 0.5f, 9.0f}},  // low over the island
        {{6.4f, 9.0f, 6.4f}, {6.5f, 0.0f, 6.3f}},   // high, looking down
        {{2.0f, 0.4f, 11.0f}, {12.0f, 0.0f, 11.0f}} // at the ground, along the coast
    };
    static const LodQuadtree tree(fieldOfSize(8193));
    const Pose& pose = poses[state.range(0)];
    const glm::mat4 vp = glm::perspective(glm::radians(45.0f), 4.0f / 3.0f, 0.1f, 100.0f) *
                         glm::lookAt(pose.eye, pose.target, glm::vec3(0.0f, 1.0f, 0.0f));
    LodSelection selection;
    tree.select(vp, pose.eye, {}, selection); // grow the output once
    for (auto _ : state) {
        tree.select(vp, pose.eye, {}, selection);
        benchmark::DoNotOptimize(selection.patches.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(selection.patches.size()));
    state.counters["patches"] = double(selection.patches.size());
    state.counters["culled"] = double(selection.culled.size());
    state.counters["triangles"] = double(selection.triangleCount());
}
BENCHMARK(BM_LodSelect)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

} // namespace
