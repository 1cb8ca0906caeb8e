// bytes -> terrain::Image (from memory) -> terrain::Heightfield. Expected failures are
// terrain::Error; a crash, a sanitizer report, another exception type, a hang or a field that
// breaks the invariants checked below is a finding.
#include "FuzzSupport.hpp"

#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/Image.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>

namespace {

using terrain::fuzz::finding;

// OpenImageIO cannot tell the format of bytes in memory, so the fuzzer names it: a known
// signature picks its reader; anything else goes to a reader chosen by the first byte, so
// mutated signatures still reach every reader's rejection paths. The formats are those a
// heightfield is documented to come from.
const char* formatOf(const std::uint8_t* data, std::size_t size) {
    auto startsWith = [&](const char* magic, std::size_t n) {
        return size >= n && std::memcmp(data, magic, n) == 0;
    };
    if (startsWith("\x89PNG", 4)) {
        return "png";
    }
    if (startsWith("II*\0", 4) || startsWith("MM\0*", 4)) {
        return "tif";
    }
    if (startsWith("BM", 2)) {
        return "bmp";
    }
    if (startsWith("Pf", 2) || startsWith("PF", 2) || startsWith("P5", 2)) {
        return "pnm"; // PFM float and PGM 8/16-bit share OpenImageIO's PNM reader
    }
    if (startsWith("v/1\x01", 4)) {
        return "exr";
    }
    static const char* const kAll[] = {"png", "tif", "bmp", "pnm", "exr"};
    return kAll[size == 0 ? 0 : data[0] % (sizeof kAll / sizeof kAll[0])];
}

void checkField(const terrain::Heightfield& field, const terrain::Image& image) {
    if (field.width() != image.width() || field.height() != image.height()) {
        finding("heightfield size differs from the image's");
    }
    if (!(field.minHeight() <= field.maxHeight())) {
        finding("minHeight > maxHeight or NaN");
    }
    for (const float h : field.heights()) {
        if (!std::isfinite(h) || h < field.minHeight() || h > field.maxHeight()) {
            finding("height not finite or outside [minHeight, maxHeight]", std::to_string(h));
        }
    }
    const float centre = field.heightAt(field.worldWidth() * 0.5f, field.worldDepth() * 0.5f);
    if (!std::isfinite(centre)) {
        finding("heightAt(centre) is not finite");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // Small limits: a header claiming a huge size must be refused before allocation, and a
    // legitimately large image only slows the fuzzer down.
    terrain::ImageLoadOptions options;
    options.maxBytes = std::size_t(4) << 20;
    terrain::Image image;
    try {
        image = terrain::Image::loadFromMemory(
            std::span(reinterpret_cast<const std::byte*>(data), size), formatOf(data, size),
            options);
    } catch (const terrain::Error&) {
        return 0;
    }
    if (image.empty()) {
        finding("loadFromMemory returned an empty image instead of throwing");
    }
    terrain::HeightfieldDesc plain;
    plain.maxBytes = std::size_t(16) << 20;
    terrain::HeightfieldDesc normalized = plain;
    normalized.normalize = true;
    for (const terrain::HeightfieldDesc& desc : {plain, normalized}) {
        try {
            checkField(terrain::Heightfield::fromImage(image, desc, "fuzz input"), image);
        } catch (const terrain::Error&) {
            // Too small (1xN) or a NaN/Inf sample: refused with a message, as documented.
        }
    }
    return 0;
}
