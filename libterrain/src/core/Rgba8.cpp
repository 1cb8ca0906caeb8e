#include "core/Rgba8.hpp"

namespace terrain::detail {

Image rgba8(Image image, std::uint8_t alpha) {
    if (image.pixelType() != PixelType::U8) {
        image = image.converted(PixelType::U8);
    }
    if (image.channels() == 4) {
        return image;
    }
    Image rgba(image.width(), image.height(), 4, PixelType::U8);
    auto in = image.u8();
    auto out = rgba.u8();
    const std::size_t pixels = std::size_t(image.width()) * std::size_t(image.height());
    for (std::size_t i = 0; i < pixels; ++i) {
        out[i * 4 + 0] = in[i * 3 + 0];
        out[i * 4 + 1] = in[i * 3 + 1];
        out[i * 4 + 2] = in[i * 3 + 2];
        out[i * 4 + 3] = alpha;
    }
    return rgba;
}

} // namespace terrain::detail
