#pragma once

#include <cstddef>

namespace terrain {

// Storage type of one channel of an Image.
enum class PixelType {
    U8,  // 8-bit unsigned integer, 0..255
    U16, // 16-bit unsigned integer, 0..65535
    F32, // 32-bit float, as stored (HDR and elevation data)
};

constexpr std::size_t bytesPerChannel(PixelType type) {
    return type == PixelType::U8 ? 1 : type == PixelType::U16 ? 2 : 4;
}

const char* toString(PixelType type);

} // namespace terrain
