#pragma once

#include <terrain/HeightfieldSource.hpp>
#include <terrain/Image.hpp>

#include <memory>
#include <string>

namespace terrain::detail {

// A plain image's samples (decoded whole by OpenImageIO): one channel as raw integer steps or
// floats, placed by HeightfieldDesc::horizontalScale. `channel` is 0-based.
std::unique_ptr<HeightfieldSource> imageHeightSource(Image&& image, std::string name,
                                                     int channel = 0);
// The same over an image the caller keeps alive for the source's lifetime.
std::unique_ptr<HeightfieldSource> imageHeightSource(const Image& image, std::string name,
                                                     int channel = 0);

} // namespace terrain::detail
