// Large buffers the library writes once from end to end (decoded images, a heightfield's
// samples, its height differences, a terrain mesh) sit on transparent huge pages where Linux offers
// them, so that first writing them faults 2 MiB at a time rather than 4 KiB (core/HugePages.hpp).
#include <terrain/Heightfield.hpp>
#include <terrain/Image.hpp>
#include <terrain/TerrainMesh.hpp>

#include "core/HeightDifferences.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace terrain {
namespace {

// The kernel's THP mode ("always", "madvise" or "never"), or "" where there is none.
std::string hugePageMode() {
    std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string line;
    std::getline(in, line);
    const auto open = line.find('[');
    const auto close = line.find(']');
    if (open == std::string::npos || close == std::string::npos || close < open) {
        return "";
    }
    return line.substr(open + 1, close - open - 1);
}

// Kilobytes of huge pages in the mapping that holds the middle of the `bytes` at `data`
// (/proc/self/smaps), or -1 when no mapping holds it. The middle: the advice splits a buffer's
// mapping in three, its unaligned ends on small pages.
long hugePageKilobytesAt(const void* data, std::size_t bytes) {
    const auto at = reinterpret_cast<std::uintptr_t>(data) + bytes / 2;
    std::ifstream smaps("/proc/self/smaps");
    std::string line;
    bool inside = false;
    while (std::getline(smaps, line)) {
        std::uintptr_t begin = 0;
        std::uintptr_t end = 0;
        char dash = 0;
        std::istringstream range(line);
        if (range >> std::hex >> begin >> dash >> end && dash == '-') {
            inside = begin <= at && at < end;
            continue;
        }
        if (inside && line.rfind("AnonHugePages:", 0) == 0) {
            return std::stol(line.substr(14));
        }
    }
    return -1;
}

class HugePagesTest : public ::testing::Test {
protected:
    void SetUp() override {
        mode = hugePageMode();
        if (mode != "always" && mode != "madvise") {
            GTEST_SKIP() << "transparent huge pages are not on here (mode '" << mode << "')";
        }
    }
    std::string mode;
};

TEST_F(HugePagesTest, ALargeImageIsOnHugePages) {
    const Image image(4096, 2048, 4, PixelType::U8); // 32 MiB, zero-filled
    EXPECT_GT(hugePageKilobytesAt(image.bytes().data(), image.bytes().size()), 0);
}

TEST_F(HugePagesTest, ALargeHeightfieldAndItsDifferencesAreOnHugePages) {
    Image image(2049, 2049, 1, PixelType::U16);
    auto codes = image.u16();
    for (std::size_t i = 0; i < codes.size(); ++i) {
        codes[i] = std::uint16_t(i % 4099);
    }
    const Heightfield field = Heightfield::fromImage(image, {});
    EXPECT_GT(hugePageKilobytesAt(field.heights().data(), field.heights().size_bytes()),
              0); // 16 MiB of samples
    const detail::HeightDifferences d = detail::heightDifferences(field);
    EXPECT_GT(hugePageKilobytesAt(d.texels.get(), d.count * sizeof(std::int16_t)), 0);
}

TEST_F(HugePagesTest, ALargeTerrainMeshIsOnHugePages) {
    const Heightfield field = Heightfield::fromSamples(
        1025, 1025, std::vector<float>(std::size_t(1025) * 1025, 1.0f), HeightfieldDesc{});
    const TerrainMesh mesh(field); // 32 MiB of vertices, 24 MiB of indices
    EXPECT_GT(hugePageKilobytesAt(mesh.vertices().data(), mesh.vertices().size_bytes()), 0);
    EXPECT_GT(hugePageKilobytesAt(mesh.indices().data(), mesh.indices().size_bytes()), 0);
}

// What the advice changes: in "madvise" mode, a buffer as large allocated without it stays on
// small pages.
TEST_F(HugePagesTest, WithoutTheAdviceABufferStaysOnSmallPagesInMadviseMode) {
    if (mode != "madvise") {
        GTEST_SKIP() << "mode '" << mode << "': every large buffer gets huge pages";
    }
    const std::vector<float> plain(std::size_t(8) << 20); // 32 MiB
    EXPECT_EQ(hugePageKilobytesAt(plain.data(), plain.size() * sizeof(float)), 0);
}

} // namespace
} // namespace terrain
