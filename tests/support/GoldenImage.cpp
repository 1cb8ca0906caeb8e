#include "support/GoldenImage.hpp"

#include <terrain/Error.hpp>

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace terrain::test {

ImageDifference compareImages(const Image& a, const Image& b, int outlierThreshold) {
    ImageDifference result;
    result.diff = Image(a.width(), a.height(), 4, PixelType::U8);
    const auto pa = a.u8();
    const auto pb = b.u8();
    auto pd = result.diff.u8();
    double sum = 0.0;
    std::size_t outliers = 0;
    const std::size_t pixels = std::size_t(a.width()) * std::size_t(a.height());
    for (std::size_t p = 0; p < pixels; ++p) {
        int pixelMax = 0;
        for (int c = 0; c < 4; ++c) {
            const std::size_t i = p * 4 + std::size_t(c);
            const int d = std::abs(int(pa[i]) - int(pb[i]));
            pixelMax = std::max(pixelMax, d);
            sum += d;
            if (c < 3) {
                pd[i] = std::uint8_t(std::min(255, d * 4));
            }
        }
        pd[p * 4 + 3] = 255;
        if (pixelMax > outlierThreshold) {
            ++outliers;
        }
        result.maxDifference = std::max(result.maxDifference, pixelMax);
    }
    result.meanDifference = sum / double(pixels * 4);
    result.outlierFraction = double(outliers) / double(pixels);
    return result;
}

std::string writeTestOutput(const Image& image, const std::string& fileName) {
    const std::filesystem::path dir = TERRAIN_TEST_OUTPUT_DIR;
    std::filesystem::create_directories(dir);
    const std::filesystem::path path = dir / fileName;
    image.save(path);
    return path.string();
}

::testing::AssertionResult matchesGolden(const Image& actual, const std::string& name,
                                         const std::string& tag, const Tolerance& tolerance) {
    const std::filesystem::path golden =
        std::filesystem::path(TERRAIN_GOLDEN_DIR) / (name + ".png");
    const char* bless = std::getenv("TERRAIN_BLESS");
    if (bless != nullptr && std::string(bless) == "1") {
        actual.save(golden);
        return ::testing::AssertionSuccess() << "blessed " << golden.string();
    }
    if (!std::filesystem::exists(golden)) {
        const std::string written = writeTestOutput(actual, name + "." + tag + ".actual.png");
        return ::testing::AssertionFailure()
               << "no golden image " << golden.string() << "; the render is at " << written
               << " (look at it, then run with TERRAIN_BLESS=1 to accept it)";
    }
    Image expected;
    try {
        expected = Image::load(golden);
    } catch (const Error& error) {
        return ::testing::AssertionFailure() << error.what();
    }
    if (expected.channels() != 4 || expected.pixelType() != PixelType::U8) {
        expected = expected.converted(PixelType::U8);
    }
    if (expected.width() != actual.width() || expected.height() != actual.height() ||
        expected.channels() != 4) {
        return ::testing::AssertionFailure()
               << "golden " << golden.string() << " is " << expected.width() << "x"
               << expected.height() << "x" << expected.channels() << ", render is "
               << actual.width() << "x" << actual.height() << "x4";
    }
    const ImageDifference d = compareImages(actual, expected, tolerance.maxDifference);
    const bool ok = d.meanDifference <= tolerance.meanDifference &&
                    d.outlierFraction <= tolerance.outlierFraction;
    std::ostringstream summary;
    summary << name << " [" << tag << "]: max difference " << d.maxDifference << ", mean "
            << d.meanDifference << ", pixels over " << tolerance.maxDifference << ": "
            << d.outlierFraction * 100.0 << "% (allowed mean " << tolerance.meanDifference
            << ", outliers " << tolerance.outlierFraction * 100.0 << "%)";
    if (ok) {
        return ::testing::AssertionSuccess() << summary.str();
    }
    const std::string actualPath = writeTestOutput(actual, name + "." + tag + ".actual.png");
    const std::string diffPath = writeTestOutput(d.diff, name + "." + tag + ".diff.png");
    return ::testing::AssertionFailure()
           << summary.str() << "\n  actual: " << actualPath << "\n  diff:   " << diffPath;
}

} // namespace terrain::test
