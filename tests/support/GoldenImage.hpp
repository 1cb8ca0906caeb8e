#pragma once

#include <terrain/Image.hpp>

#include <gtest/gtest.h>

#include <string>

namespace terrain::test {

// Rasterisers differ at edges, so goldens are compared per channel (0..255) with a maximum and a
// mean tolerance over all pixels.
struct Tolerance {
    int maxDifference = 24;      // largest allowed difference of any channel of any pixel
    double meanDifference = 0.5; // largest allowed mean difference over all channels
    // Pixels allowed to exceed maxDifference (fraction of all pixels), for edge coverage noise.
    double outlierFraction = 0.001;
};

struct ImageDifference {
    int maxDifference = 0;
    double meanDifference = 0.0;
    double outlierFraction = 0.0;
    Image diff; // |a - b| scaled for viewing
};

// Compares two RGBA8 images of equal size.
ImageDifference compareImages(const Image& a, const Image& b, int outlierThreshold);

// Compares `actual` with tests/golden/<name>.png. With TERRAIN_BLESS=1 in the environment the
// golden is (re)written instead. On failure the actual and diff images are written to
// <build>/tests/output/<name>.<tag>.actual.png and .diff.png.
::testing::AssertionResult matchesGolden(const Image& actual, const std::string& name,
                                         const std::string& tag, const Tolerance& tolerance = {});

// Writes an image to the test output folder (for looking at renders); returns its path.
std::string writeTestOutput(const Image& image, const std::string& fileName);

} // namespace terrain::test
