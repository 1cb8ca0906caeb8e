// bytes -> a GDAL in-memory file (/vsimem/) -> terrain::Heightfield::load, the path a GeoTIFF,
// COG or ESRI ASCII grid from a user takes (GDAL picks the driver by content). Expected failures
// are terrain::Error; a crash, a sanitizer report, another exception type, a hang or a field that
// breaks the invariants checked below is a finding. terrain.heightfield.maxBytes is small, so a
// header claiming a huge raster must be refused before anything is allocated for it.
#include "FuzzSupport.hpp"

#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>

#include <cpl_vsi.h>
#include <gdal_priv.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace {

using terrain::fuzz::finding;

void checkField(const terrain::Heightfield& field) {
    if (field.width() < 2 || field.height() < 2) {
        finding("a loaded field is smaller than 2x2");
    }
    if (!(field.spacing().x > 0.0f && field.spacing().y > 0.0f) ||
        !std::isfinite(field.spacing().x + field.spacing().y)) {
        finding("sample spacing not finite and > 0");
    }
    if (!(field.minHeight() <= field.maxHeight())) {
        finding("minHeight > maxHeight or NaN");
    }
    for (const float h : field.heights()) {
        if (!std::isfinite(h) || h < field.minHeight() || h > field.maxHeight()) {
            finding("height not finite or outside [minHeight, maxHeight]", std::to_string(h));
        }
    }
    if (field.holeCount() >= std::size_t(field.width()) * std::size_t(field.height())) {
        finding("a field of nothing but holes was accepted");
    }
    const glm::vec3 centre = field.worldMin() + 0.5f * (field.worldMax() - field.worldMin());
    if (!std::isfinite(field.heightAt(centre.x, centre.z))) {
        finding("heightAt(centre) is not finite");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool registered = [] {
        GDALAllRegister();
        CPLSetConfigOption("CPL_DEBUG", "OFF");
        CPLSetConfigOption("GDAL_PAM_ENABLED", "NO"); // no .aux.xml written beside the input
        return true;
    }();
    (void)registered;
    const std::string path = "/vsimem/fuzz-input.tif";
    // GDAL reads the bytes in place (no copy, not owned); the file is unlinked before return.
    VSILFILE* file =
        VSIFileFromMemBuffer(path.c_str(), const_cast<GByte*>(data), vsi_l_offset(size), FALSE);
    if (file == nullptr) {
        finding("VSIFileFromMemBuffer failed");
    }
    VSIFCloseL(file);
    terrain::HeightfieldDesc desc;
    // 1 MiB (262144 samples): every path a raster takes (blocks, tiles, overviews, the warp into
    // metres) shows at that size. A larger limit only let the fuzzer keep inputs such as a
    // 6 x 63739 geographic strip in 12748 blocks, seconds each under the sanitizers, and the
    // run's rate fell twentyfold as they filled the corpus.
    desc.maxBytes = std::size_t(1) << 20;
    try {
        checkField(terrain::Heightfield::load(path, desc));
    } catch (const terrain::Error&) {
        // Not a raster GDAL or OpenImageIO reads, too small, too large, all nodata, rotated, ...
    }
    VSIUnlink(path.c_str());
    return 0;
}
