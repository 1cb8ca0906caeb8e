#include "core/ImageHeightSource.hpp"

#include <terrain/Error.hpp>

#include <optional>

namespace terrain::detail {

namespace {

class ImageHeightSource final : public HeightfieldSource {
public:
    ImageHeightSource(std::optional<Image> owned, const Image* image, std::string name, int channel)
        : m_owned(std::move(owned))
        , m_image(m_owned ? &*m_owned : image)
        , m_channel(channel) {
        // An empty image is refused by its size, where the caller checks it.
        if (!m_image->empty() && (channel < 0 || channel >= m_image->channels())) {
            throw Error(ErrorCode::BadData, "terrain.heightfield.band: '" + name + "' has " +
                                                std::to_string(m_image->channels()) +
                                                " channel(s); band " + std::to_string(channel + 1) +
                                                " is not one of them");
        }
        m_info.name = std::move(name);
        m_info.width = m_image->width();
        m_info.height = m_image->height();
        m_info.type = m_image->pixelType();
    }

    void readRows(int firstRow, int rowCount, std::span<float> out) override {
        const std::size_t w = std::size_t(m_info.width);
        const std::size_t first = std::size_t(firstRow) * w;
        const std::size_t count = std::size_t(rowCount) * w;
        switch (m_image->pixelType()) {
        case PixelType::U8:
            copyChannel(m_image->u8(), first, count, out);
            break;
        case PixelType::U16:
            copyChannel(m_image->u16(), first, count, out);
            break;
        case PixelType::F32:
            copyChannel(m_image->f32(), first, count, out);
            break;
        }
    }

private:
    template <typename T>
    void copyChannel(std::span<const T> pixels, std::size_t first, std::size_t count,
                     std::span<float> out) const {
        const auto channels = std::size_t(m_image->channels());
        const T* p = pixels.data() + first * channels + std::size_t(m_channel);
        for (std::size_t k = 0; k < count; ++k) {
            out[k] = float(p[k * channels]);
        }
    }

    std::optional<Image> m_owned;
    const Image* m_image;
    int m_channel;
};

} // namespace

std::unique_ptr<HeightfieldSource> imageHeightSource(Image&& image, std::string name, int channel) {
    return std::make_unique<ImageHeightSource>(std::move(image), nullptr, std::move(name), channel);
}

std::unique_ptr<HeightfieldSource> imageHeightSource(const Image& image, std::string name,
                                                     int channel) {
    return std::make_unique<ImageHeightSource>(std::nullopt, &image, std::move(name), channel);
}

} // namespace terrain::detail
