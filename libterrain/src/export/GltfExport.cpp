#include <terrain/Error.hpp>
#include <terrain/GltfExport.hpp>
#include <terrain/Image.hpp>
#include <terrain/TerrainMesh.hpp>

#include "core/AtomicFile.hpp"
#include "core/ProceduralTextures.hpp"
#include "export/GltfChunkStream.hpp"
#include "export/GltfFiles.hpp"
#include "export/GltfGeometry.hpp"
#include "export/GltfImages.hpp"
#include "export/GltfMeshopt.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace terrain {

void GltfExportDesc::validate() const {
    scene.validate();
    auto fail = [](const char* field, const std::string& what) {
        throw Error(ErrorCode::InvalidValue, std::string("GltfExportDesc.") + field + ": " + what);
    };
    if (lodLevel < 0 || lodLevel > kMaxLodLevel) {
        fail("lodLevel",
             std::to_string(lodLevel) + " must be in 0.." + std::to_string(kMaxLodLevel));
    }
    if (!(maxError >= 0.0f) || !std::isfinite(maxError)) {
        fail("maxError", "must be a finite number >= 0 (0 turns it off)");
    }
    if (bakedTextureSize != 0 && (bakedTextureSize < 2 || bakedTextureSize > 16384)) {
        fail("bakedTextureSize", std::to_string(bakedTextureSize) + " must be 0 or 2..16384");
    }
    if (compression != Compression::None && compression != Compression::Meshopt) {
        fail("compression", "must be None or Meshopt");
    }
    if (threads < 0) {
        fail("threads", "must be 0 (automatic) or a positive count");
    }
    if (!std::isfinite(time)) {
        fail("time", "must be a finite number of seconds");
    }
}

namespace {

using detail::GltfBinary;
using nlohmann::json;

constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kByte = 5120;
constexpr int kUnsignedShort = 5123;
constexpr int kShort = 5122;
constexpr int kUnsignedInt = 5125;
constexpr int kFloat = 5126;

bool isGlb(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".glb") {
        return true;
    }
    if (ext == ".gltf") {
        return false;
    }
    throw Error(ErrorCode::InvalidValue,
                "output '" + path.string() + "': the name must end in .glb or .gltf");
}

json vec3(const glm::vec3& v) {
    return json::array({v.x, v.y, v.z});
}

json bounds(const std::array<double, 3>& v, bool integer) {
    json a = json::array();
    for (double x : v) {
        // Quantized bounds are the stored integers; written as integers, not 12.0.
        a.push_back(integer ? json(std::int64_t(x)) : json(float(x)));
    }
    return a;
}

// Builds the JSON document alongside the binary buffer.
class Document {
public:
    json doc = json::object();
    GltfBinary binary;

    Document() {
        for (const char* key : {"accessors", "bufferViews", "meshes", "nodes", "materials",
                                "images", "textures", "samplers"}) {
            doc[key] = json::array();
        }
    }

    int bufferView(std::vector<std::uint8_t>&& bytes, int stride, int target) {
        const std::size_t length = bytes.size();
        return view(binary.append(std::move(bytes)), length, stride, target);
    }

    // A view of `length` bytes that the piece source makes during the write.
    int deferredView(std::size_t length, std::size_t piece, int stride, int target) {
        return view(binary.appendDeferred(length, piece), length, stride, target);
    }

    // EXT_meshopt_compression: `compressed` goes into the real buffer (0), while the view
    // itself describes the decoded layout (`count` elements of `stride` bytes) inside the
    // fallback buffer (1), which has no data.
    int compressedView(std::vector<std::uint8_t>&& compressed, std::size_t count, int stride,
                       bool indices) {
        const std::size_t length = compressed.size();
        const std::size_t offset = binary.append(std::move(compressed));
        json view = detail::meshoptBufferView(offset, length, fallbackSize, count,
                                              std::size_t(stride), indices);
        fallbackSize += detail::meshoptFallbackBytes(count, std::size_t(stride));
        return push("bufferViews", std::move(view));
    }

    // Bytes the decoded compressed views take in the fallback buffer.
    std::size_t fallbackSize = 0;

    int accessor(int view, std::size_t offset, int componentType, bool normalized,
                 std::size_t count, const char* type) {
        json a = {{"bufferView", view},
                  {"componentType", componentType},
                  {"count", count},
                  {"type", type}};
        if (offset > 0) {
            a["byteOffset"] = offset;
        }
        if (normalized) {
            a["normalized"] = true;
        }
        return push("accessors", std::move(a));
    }

    int view(std::size_t offset, std::size_t length, int stride, int target) {
        json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
        if (stride > 0) {
            v["byteStride"] = stride;
        }
        if (target > 0) {
            v["target"] = target;
        }
        return push("bufferViews", std::move(v));
    }

    int push(const char* key, json value) {
        doc[key].push_back(std::move(value));
        return int(doc[key].size()) - 1;
    }
};

// An image destined for the asset: in the buffer for .glb, beside the .gltf otherwise.
struct PendingImage {
    std::string name;
    detail::EncodedImage encoded;
};

// The baked procedural colouring over the mesh: one texel per mesh vertex up to maxSize a side.
Image bakeTerrainColour(const TerrainMesh& mesh, const TerrainDesc& terrain, int width,
                        int height) {
    Image image(width, height, 3, PixelType::U8);
    auto px = image.u8();
    const auto vertices = mesh.vertices();
    for (int y = 0; y < height; ++y) {
        const int r =
            height > 1 ? int(std::lround(double(y) * (mesh.rows() - 1) / (height - 1))) : 0;
        for (int x = 0; x < width; ++x) {
            const int c =
                width > 1 ? int(std::lround(double(x) * (mesh.columns() - 1) / (width - 1))) : 0;
            const TerrainVertex& v =
                vertices[std::size_t(r) * std::size_t(mesh.columns()) + std::size_t(c)];
            const glm::vec3 colour = detail::proceduralColourSrgb(
                v.position.y, 1.0f - v.normal.y, terrain.coastHeight, terrain.snowHeight);
            std::uint8_t* p = &px[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3];
            for (int k = 0; k < 3; ++k) {
                p[k] = std::uint8_t(std::lround(std::clamp(colour[k], 0.0f, 1.0f) * 255.0f));
            }
        }
    }
    return image;
}

void addPrimitiveJson(Document& d, json& primitives, int vertexView, int indexView,
                      std::size_t vertexCount, std::size_t indexCount, bool quantized,
                      bool wideIndices, const std::array<double, 3>& min,
                      const std::array<double, 3>& max, int material) {
    const int position = quantized ? d.accessor(vertexView, 0, kShort, true, vertexCount, "VEC3")
                                   : d.accessor(vertexView, 0, kFloat, false, vertexCount, "VEC3");
    d.doc["accessors"][std::size_t(position)]["min"] = bounds(min, quantized);
    d.doc["accessors"][std::size_t(position)]["max"] = bounds(max, quantized);
    const int normal = quantized ? d.accessor(vertexView, 8, kByte, true, vertexCount, "VEC3")
                                 : d.accessor(vertexView, 12, kFloat, false, vertexCount, "VEC3");
    const int uv = quantized ? d.accessor(vertexView, 12, kUnsignedShort, true, vertexCount, "VEC2")
                             : d.accessor(vertexView, 24, kFloat, false, vertexCount, "VEC2");
    const int indices = d.accessor(indexView, 0, wideIndices ? kUnsignedInt : kUnsignedShort, false,
                                   indexCount, "SCALAR");
    primitives.push_back(
        {{"attributes", {{"POSITION", position}, {"NORMAL", normal}, {"TEXCOORD_0", uv}}},
         {"indices", indices},
         {"material", material},
         {"mode", 4}});
}

json material(const char* name, const glm::vec3& factor, int texture, float roughness,
              bool doubleSided) {
    json pbr = {{"baseColorFactor", {factor.x, factor.y, factor.z, 1.0f}},
                {"metallicFactor", 0.0f},
                {"roughnessFactor", roughness}};
    if (texture >= 0) {
        pbr["baseColorTexture"] = {{"index", texture}};
    }
    json m = {{"name", name}, {"pbrMetallicRoughness", pbr}};
    if (doubleSided) {
        m["doubleSided"] = true;
    }
    return m;
}

// Enough for a GIS user to place the asset back: the CRS, where the world origin is in it, and
// the geotransforms (docs/real-terrain.md).
json georeferenceJson(const Georeference& g) {
    auto array6 = [](const std::array<double, 6>& a) {
        return json::array({a[0], a[1], a[2], a[3], a[4], a[5]});
    };
    json out = {{"frame", "metres, +x east, +y up, +z south, origin at the grid's centre"},
                {"sourceCrsWkt", g.sourceCrsWkt},
                {"sourceGeotransform", array6(g.sourceGeotransform)},
                {"originInSource", {g.originInSource.x, g.originInSource.y}},
                {"gridCrsWkt", g.gridCrsWkt},
                {"gridGeotransform", array6(g.gridGeotransform)},
                {"originInGrid", {g.originInGrid.x, g.originInGrid.y}},
                {"gridUnitMetres", g.gridUnitMetres},
                {"verticalUnitMetres", g.verticalUnitMetres},
                {"resampled", g.resampled}};
    if (g.sourceEpsg != 0) {
        out["sourceEpsg"] = g.sourceEpsg;
    }
    if (g.gridEpsg != 0) {
        out["gridEpsg"] = g.gridEpsg;
    }
    return out;
}

} // namespace

GltfExportStats exportGltf(const std::filesystem::path& path, const TerrainMesh& terrain,
                           const GltfExportDesc& desc) {
    const auto start = std::chrono::steady_clock::now();
    desc.validate();
    const bool glb = isGlb(path);
    {
        // Fails now, before any work, when the folder is missing or not writable.
        AtomicFile probe(path);
    }
    const std::string stem = path.stem().string();
    const auto& progress = desc.progress;
    const TerrainDesc& terrainDesc = desc.scene.terrain;
    const WaterDesc& waterDesc = desc.scene.water;

    const detail::GltfGrid grid = detail::makeGltfGrid(terrain, desc.lodLevel);
    std::vector<PendingImage> images;

    // Terrain material: the colour texture, else the baked procedural colouring.
    detail::GltfChunkOptions options;
    options.quantize = desc.quantize;
    options.compress = desc.compression == GltfExportDesc::Compression::Meshopt;
    if (options.compress) {
        // Index codec version 1, the one EXT_meshopt_compression specifies (header 0xe1); set
        // before the workers start since it is meshoptimizer's global state.
        detail::setMeshoptIndexVersion();
    }
    options.maxError = desc.maxError;
    glm::vec3 terrainFactor(1.0f);
    const bool procedural = terrainDesc.colourTexture.empty();
    if (procedural) {
        const int size = desc.bakedTextureSize > 0 ? desc.bakedTextureSize
                                                   : GltfExportDesc::kDefaultBakedTextureSize;
        // Powers of two: WebGL 1 viewers only mipmap those (the validator notes the others).
        auto pow2 = [size](int n) {
            int p = 1;
            while (p * 2 <= std::min(n, size)) {
                p *= 2;
            }
            return std::max(p, 2);
        };
        const int width = pow2(terrain.columns());
        const int height = pow2(terrain.rows());
        const Image baked = bakeTerrainColour(terrain, terrainDesc, width, height);
        if (desc.textures) {
            options.uv = {.baked = true, .textureWidth = width, .textureHeight = height};
            images.push_back({stem + "-terrain", detail::encodePng(baked)});
        } else {
            terrainFactor = detail::averageLinearColour(baked);
        }
    } else if (desc.textures) {
        images.push_back({stem + "-terrain", detail::encodeImageFile(terrainDesc.colourTexture)});
    } else {
        terrainFactor = detail::averageLinearColour(Image::load(terrainDesc.colourTexture));
    }
    if (progress) {
        progress(0.05);
    }

    // Chunks: measured now and built while the file is written when their sizes follow from
    // the grid; otherwise (simplified or compressed) built now, in parallel. The calling thread
    // works too and reports progress.
    std::vector<detail::GltfChunk> chunks = detail::planGltfChunks(grid);
    if (desc.maxTriangles > 0) {
        std::size_t total = 0;
        for (const auto& c : chunks) {
            total +=
                std::size_t(c.lastRow - c.firstRow) * std::size_t(c.lastColumn - c.firstColumn) * 2;
        }
        options.triangleRatio = std::min(1.0, double(desc.maxTriangles) / double(total));
        // A ratio of exactly 1 would mean "no target"; keep the mesh as is then.
        if (options.triangleRatio >= 1.0 && desc.maxError <= 0.0f) {
            options.triangleRatio = 0.0;
        }
    }
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t threadCount = std::min<std::size_t>(
        chunks.size(), desc.threads > 0 ? std::size_t(desc.threads) : std::size_t(hardware));
    const bool streaming = detail::gltfStreaming() && detail::gltfChunksMeasurable(options);
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> done{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto work = [&](bool report) {
        detail::GltfChunkBytes scratch;
        for (;;) {
            const std::size_t i = next.fetch_add(1);
            if (i >= chunks.size()) {
                return;
            }
            try {
                if (streaming) {
                    detail::measureGltfChunk(grid, options, chunks[i]);
                } else {
                    // Built in this worker's scratch, kept in exactly sized copies until the
                    // write (compressed streams are a fraction of the scratch's size).
                    detail::buildGltfChunk(grid, options, chunks[i], scratch);
                    chunks[i].bytes.vertices.assign(scratch.vertices.begin(),
                                                    scratch.vertices.end());
                    chunks[i].bytes.indices.assign(scratch.indices.begin(), scratch.indices.end());
                }
            } catch (...) {
                std::lock_guard lock(failureMutex);
                failure = std::current_exception();
                next.store(chunks.size());
                return;
            }
            const std::size_t finished = done.fetch_add(1) + 1;
            if (report && progress) {
                progress(0.05 +
                         (streaming ? 0.05 : 0.5) * double(finished) / double(chunks.size()));
            }
        }
    };
    std::vector<std::thread> workers;
    for (std::size_t t = 1; t < threadCount; ++t) {
        workers.emplace_back(work, false);
    }
    work(true);
    for (auto& w : workers) {
        w.join();
    }
    if (failure) {
        std::rethrow_exception(failure);
    }
    // Chunks that lie wholly in holes have no triangles and are left out (before the stream is
    // made, which writes every chunk it is given).
    std::erase_if(chunks, [](const detail::GltfChunk& c) { return c.indexCount == 0; });
    if (chunks.empty()) {
        throw Error(ErrorCode::BadData, "glTF export '" + path.string() +
                                            "': every cell of the terrain touches a hole " +
                                            "(nodata), so there is no triangle to export");
    }

    // Document: buffer views in chunk order, so the file is written front to back.
    Document d;
    GltfExportStats stats;
    d.doc["asset"] = {{"version", "2.0"}, {"generator", "libterrain glTF export"}};
    json extensions = json::array();
    if (desc.quantize) {
        extensions.push_back("KHR_mesh_quantization");
    }
    if (options.compress) {
        extensions.push_back("EXT_meshopt_compression");
    }
    if (!extensions.empty()) {
        // Both are required: quantized attributes mean nothing to a reader without
        // KHR_mesh_quantization, and the compressed file has no uncompressed data to fall
        // back on.
        d.doc["extensionsUsed"] = extensions;
        d.doc["extensionsRequired"] = extensions;
    }
    const int terrainTexture = desc.textures ? 0 : -1;
    d.push("materials", material("terrain", terrainFactor, terrainTexture, 1.0f, false));
    json terrainNode = {{"name", "terrain"}};
    json terrainPrimitives = json::array();
    json children = json::array();
    for (std::size_t i = 0; i < chunks.size(); ++i) {
        detail::GltfChunk& chunk = chunks[i];
        const std::size_t vertexCount = chunk.vertexCount;
        const std::size_t indexCount = chunk.indexCount;
        stats.terrainVertices += vertexCount;
        stats.terrainTriangles += indexCount / 3;
        stats.simplificationError = std::max(stats.simplificationError, chunk.simplificationError);
        const int stride = int(desc.quantize ? detail::kQuantizedStride : detail::kFloatStride);
        int vertexView = 0;
        int indexView = 0;
        if (streaming) {
            vertexView =
                d.deferredView(vertexCount * std::size_t(stride),
                               detail::GltfChunkStream::vertexPiece(i), stride, kArrayBuffer);
            indexView = d.deferredView(indexCount * 2, detail::GltfChunkStream::indexPiece(i), 0,
                                       kElementArrayBuffer);
        } else if (options.compress) {
            vertexView =
                d.compressedView(std::move(chunk.bytes.vertices), vertexCount, stride, false);
            indexView = d.compressedView(std::move(chunk.bytes.indices), indexCount, 2, true);
        } else {
            vertexView = d.bufferView(std::move(chunk.bytes.vertices), stride, kArrayBuffer);
            indexView = d.bufferView(std::move(chunk.bytes.indices), 0, kElementArrayBuffer);
        }
        if (desc.quantize) {
            // Each quantized chunk needs its own dequantizing transform, hence its own node.
            json primitives = json::array();
            addPrimitiveJson(d, primitives, vertexView, indexView, vertexCount, indexCount, true,
                             false, chunk.min, chunk.max, 0);
            const int mesh =
                d.push("meshes", {{"name", "terrain-chunk"}, {"primitives", primitives}});
            const int node =
                d.push("nodes", {{"name", "terrain-chunk-" + std::to_string(chunk.firstRow) + "-" +
                                              std::to_string(chunk.firstColumn)},
                                 {"mesh", mesh},
                                 {"translation", vec3(chunk.translation)},
                                 {"scale", vec3(glm::vec3(chunk.scale))}});
            children.push_back(node);
        } else {
            addPrimitiveJson(d, terrainPrimitives, vertexView, indexView, vertexCount, indexCount,
                             false, false, chunk.min, chunk.max, 0);
        }
        ++stats.chunks;
    }
    if (desc.quantize) {
        terrainNode["children"] = children;
    } else {
        terrainNode["mesh"] =
            d.push("meshes", {{"name", "terrain"}, {"primitives", terrainPrimitives}});
    }
    terrainNode["extras"] = {{"region",
                              {{"firstRow", terrain.firstRow()},
                               {"firstColumn", terrain.firstColumn()},
                               {"rows", terrain.rows()},
                               {"columns", terrain.columns()}}},
                             {"lodLevel", desc.lodLevel},
                             {"maxError", desc.maxError},
                             {"maxTriangles", desc.maxTriangles},
                             {"quantized", desc.quantize},
                             {"compression", options.compress ? "meshopt" : "none"},
                             {"colouring", procedural ? "baked procedural" : "colour texture"},
                             {"holeSamples", terrain.holeCount()}};
    if (terrain.georeference()) {
        terrainNode["extras"]["georeference"] = georeferenceJson(*terrain.georeference());
    }
    stats.holeSamples = terrain.holeCount();
    json sceneNodes = json::array();
    sceneNodes.push_back(d.push("nodes", terrainNode));
    stats.vertices = stats.terrainVertices;
    stats.triangles = stats.terrainTriangles;

    if (desc.water) {
        detail::GltfWaterMesh water = detail::buildGltfWater(waterDesc, desc.time);
        glm::vec3 factor = waterDesc.tint;
        int texture = -1;
        if (desc.textures) {
            texture = 1;
            images.push_back(
                {stem + "-water", waterDesc.texture.empty()
                                      ? detail::encodePng(detail::rippleTexture(128, 7))
                                      : detail::encodeImageFile(waterDesc.texture)});
        } else {
            factor *= detail::averageLinearColour(waterDesc.texture.empty()
                                                      ? detail::rippleTexture(128, 7)
                                                      : Image::load(waterDesc.texture));
        }
        const int waterMaterial =
            d.push("materials", material("water", factor, texture, 0.1f, true));
        const int stride = int(detail::kFloatStride);
        const std::size_t indexSize = water.wideIndices ? 4 : 2;
        int vertexView = 0;
        int indexView = 0;
        if (options.compress) {
            vertexView =
                d.compressedView(detail::encodeMeshoptVertices(water.vertexBytes, water.vertexCount,
                                                               detail::kFloatStride),
                                 water.vertexCount, stride, false);
            indexView =
                d.compressedView(detail::encodeMeshoptTriangles(water.indexBytes, water.indexCount,
                                                                indexSize, water.vertexCount),
                                 water.indexCount, int(indexSize), true);
        } else {
            vertexView = d.bufferView(std::move(water.vertexBytes), stride, kArrayBuffer);
            indexView = d.bufferView(std::move(water.indexBytes), 0, kElementArrayBuffer);
        }
        json primitives = json::array();
        addPrimitiveJson(d, primitives, vertexView, indexView, water.vertexCount, water.indexCount,
                         false, water.wideIndices, water.min, water.max, waterMaterial);
        const int mesh = d.push("meshes", {{"name", "water"}, {"primitives", primitives}});
        sceneNodes.push_back(d.push(
            "nodes", {{"name", "water"}, {"mesh", mesh}, {"extras", {{"time", desc.time}}}}));
        stats.vertices += water.vertexCount;
        stats.triangles += water.indexCount / 3;
    }

    // Textures: terrain first (index 0), water second (index 1), as the materials expect.
    std::vector<detail::GltfImageFile> imageFiles;
    for (std::size_t i = 0; i < images.size(); ++i) {
        const bool isWater = images[i].name == stem + "-water";
        const int sampler = d.push("samplers", {{"magFilter", 9729},
                                                {"minFilter", 9987},
                                                {"wrapS", isWater ? 10497 : 33071},
                                                {"wrapT", isWater ? 10497 : 33071}});
        json image = {{"name", isWater ? "water" : "terrain"}};
        detail::EncodedImage& encoded = images[i].encoded;
        if (glb) {
            image["mimeType"] = encoded.mimeType;
            image["bufferView"] = d.bufferView(std::move(encoded.bytes), 0, 0);
        } else {
            const std::string fileName = images[i].name + encoded.extension;
            image["uri"] = detail::uriEncode(fileName);
            imageFiles.push_back({fileName, std::move(encoded.bytes)});
        }
        const int source = d.push("images", image);
        d.push("textures", {{"sampler", sampler}, {"source", source}});
    }

    const std::string binName = stem + ".bin";
    if (d.binary.size() > 0) {
        json buffer = {{"byteLength", d.binary.size()}};
        if (!glb) {
            buffer["uri"] = detail::uriEncode(binName);
        }
        d.doc["buffers"] = json::array({buffer});
    }
    if (d.fallbackSize > 0) {
        // No uri and not the GLB chunk: a placeholder, as EXT_meshopt_compression allows for
        // files that require the extension.
        d.doc["buffers"].push_back(
            {{"byteLength", d.fallbackSize},
             {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
    }
    for (const char* key :
         {"accessors", "bufferViews", "meshes", "materials", "images", "textures", "samplers"}) {
        if (d.doc[key].empty()) {
            d.doc.erase(key); // empty arrays are not allowed by the schema
        }
    }
    d.doc["scenes"] = json::array(
        {{{"name", "libterrain"},
          {"nodes", sceneNodes},
          {"extras",
           // File names only: an asset handed on should not
           // reveal the exporter's folders.
           {{"scene", json::parse(desc.scene.toJson(SceneDesc::PathForm::FileNameOnly))},
            {"export",
             {{"water", desc.water},
              {"time", desc.time},
              {"lodLevel", desc.lodLevel},
              {"maxError", desc.maxError},
              {"maxTriangles", desc.maxTriangles},
              {"quantize", desc.quantize},
              {"compression", options.compress ? "meshopt" : "none"},
              {"textures", desc.textures}}}}}}});
    d.doc["scene"] = 0;
    if (progress) {
        progress(0.6);
    }
    // The workers start on the chunks while the JSON is serialized and the files are created.
    std::optional<detail::GltfChunkStream> stream;
    if (streaming) {
        stream.emplace(grid, options, chunks, threadCount);
    }
    const detail::GltfWritten written =
        detail::writeGltfFiles(path, glb, d.doc, d.binary, stream ? &*stream : nullptr, binName,
                               imageFiles, desc.syncToDisk, progress, streaming ? 0.1 : 0.6);
    stats.files = written.files;
    stats.bytes = written.bytes;
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

} // namespace terrain
