#pragma once

// Images for the glTF export: encoding to PNG in memory, and the terrain's procedural colouring
// as a CPU mirror of shaders/terrain.frag, so a baked texture looks like the renderer's terrain.

#include <terrain/Image.hpp>

#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace terrain::detail {

// Bytes of an image file a glTF may embed (PNG or JPEG) and its MIME type.
struct EncodedImage {
    std::vector<std::uint8_t> bytes;
    std::string mimeType;  // "image/png" or "image/jpeg"
    std::string extension; // ".png" or ".jpg"
};

// A PNG or JPEG file as it is; any other image (BMP, TIFF, ...) re-encoded as 8-bit PNG.
EncodedImage encodeImageFile(const std::filesystem::path& source);
// An image encoded in memory as 8-bit PNG (converted from 16-bit or float when needed).
EncodedImage encodePng(const Image& image);

// Mean colour of an sRGB image, in linear RGB (what a flat baseColorFactor should be).
glm::vec3 averageLinearColour(const Image& image);

// The renderer's height/slope colouring (terrain.frag's proceduralColour) in sRGB, 0..1:
// sand below coastHeight, grass above, rock on slopes, snow from snowHeight. slope = 1 - normal.y.
glm::vec3 proceduralColourSrgb(float height, float slope, float coastHeight, float snowHeight);

// sRGB component to linear, the 2.2 power the shaders use.
float srgbToLinear(float v);

} // namespace terrain::detail
