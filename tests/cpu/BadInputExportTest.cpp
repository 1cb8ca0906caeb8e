// The bad-input catalogue (docs/bad-input.md), glTF export outputs: a directory given as the file
// and a full disk are terrain::Errors naming the output, and leave the folder as it was, for .glb
// and for .gltf (which writes a .bin and images beside it).
#include "BadInputSupport.hpp"

#include <terrain/GltfExport.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/TerrainMesh.hpp>

namespace terrain::test {
namespace {

TerrainMesh smallIsland() {
    return TerrainMesh(generateIsland({.width = 65}));
}

TEST(BadInput, ExportToADirectory) {
    const ScratchDir dir;
    fs::create_directories(dir / "out.glb");
    fs::create_directories(dir / "out.gltf");
    const auto before = snapshot(dir.path());
    const TerrainMesh mesh = smallIsland();
    expectErrorNaming([&] { exportGltf(dir / "out.glb", mesh); }, {"out.glb", "is a directory"});
    expectErrorNaming([&] { exportGltf(dir / "out.gltf", mesh); }, {"out.gltf", "is a directory"});
    EXPECT_EQ(snapshot(dir.path()), before);
}

TEST(BadInput, ExportToAMissingFolder) {
    const ScratchDir dir;
    const fs::path folder = dir / "none";
    const TerrainMesh mesh = smallIsland();
    for (const char* name : {"x.glb", "x.gltf"}) {
        expectErrorNaming([&] { exportGltf(folder / name, mesh); },
                          {(folder / name).string(), "'" + folder.string() + "' does not exist"});
    }
    EXPECT_TRUE(snapshot(dir.path()).empty());
}

TEST(BadInput, ExportToUnwritableFolder) {
    const ScratchDir dir;
    const fs::path folder = unwritableFolder(dir);
    const TerrainMesh mesh = smallIsland();
    for (const char* name : {"terrain-bad-input.glb", "terrain-bad-input.gltf"}) {
        // A .gltf names the first of its files that cannot be created (the .bin next to it).
        expectErrorNaming([&] { exportGltf(folder / name, mesh); },
                          {(folder / "terrain-bad-input.").string()});
        EXPECT_FALSE(fs::exists(folder / name));
    }
    if (folder != "/proc") {
        EXPECT_TRUE(snapshot(folder).empty());
    }
}

TEST(BadInput, ExportToAFullDisk) {
    const ScratchDir dir;
    const TerrainMesh mesh = smallIsland();
    for (const char* name : {"old.glb", "old.gltf"}) {
        SCOPED_TRACE(name);
        writeBytes(dir / name, "old bytes");
        const auto before = snapshot(dir.path());
        const std::string error =
            errorUnderFileSizeLimit(4096, [&] { exportGltf(dir / name, mesh); });
        // A .gltf is three files; the message names the one whose write failed (old.bin, say).
        EXPECT_NE(error.find((dir / "old.").string()), std::string::npos) << error;
        EXPECT_NE(error.find("File too large"), std::string::npos) << error;
        EXPECT_EQ(snapshot(dir.path()), before);
    }
}

} // namespace
} // namespace terrain::test
