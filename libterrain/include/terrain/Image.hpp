#pragma once

#include <terrain/ImageLoadOptions.hpp>
#include <terrain/PixelType.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

namespace terrain {

// A 2D image of 1-4 interleaved channels that keeps its source's pixel type. Rows are stored top
// row first (as image files store them). Reading and writing go through OpenImageIO.
class Image {
public:
    Image() = default;
    // A zero-filled image; throws Error when a size or the channel count is out of range.
    Image(int width, int height, int channels, PixelType type);

    // Reads any format OpenImageIO reads (BMP, PNG, TIFF, EXR, HDR, JPEG ...). Paletted images come
    // back as RGB. Throws Error naming the path and what went wrong (missing, truncated, too large,
    // not an image).
    static Image load(const std::filesystem::path& path, const ImageLoadOptions& options = {});
    // Reads an image held in memory (embedded in a program, unpacked from an archive). OpenImageIO
    // cannot tell a format from bytes in memory, so `format` names it: an extension ("png",
    // ".tif") or a file name ending in one ("heightmap.exr"); it also names the source in errors.
    // Formats whose reader reads files only throw Error, as does everything load() refuses.
    static Image loadFromMemory(std::span<const std::byte> bytes, std::string_view format,
                                const ImageLoadOptions& options = {});

    // Writes PNG (8/16-bit), EXR (float) or any format OpenImageIO writes, chosen by extension.
    // The file is written to a temporary name in the same folder and renamed at the end, so a
    // failure never leaves a partial file or destroys an existing one.
    void save(const std::filesystem::path& path) const;
    // Encodes into memory in a format named as for loadFromMemory ("png", ".exr"), e.g. to
    // embed in another file. Formats whose writer writes files only throw Error.
    std::vector<std::byte> encode(std::string_view format) const;

    int width() const { return m_width; }
    int height() const { return m_height; }
    int channels() const { return m_channels; }
    PixelType pixelType() const { return m_type; }
    bool empty() const { return m_width == 0 || m_height == 0; }
    std::size_t sizeInBytes() const { return m_data.size(); }

    std::span<std::byte> bytes() { return m_data; }
    std::span<const std::byte> bytes() const { return m_data; }

    // Typed views; throw Error when the pixel type does not match.
    std::span<std::uint8_t> u8();
    std::span<const std::uint8_t> u8() const;
    std::span<std::uint16_t> u16();
    std::span<const std::uint16_t> u16() const;
    std::span<float> f32();
    std::span<const float> f32() const;

    // Channel c of pixel (x, y) converted to float: U8 and U16 are normalised to 0..1, F32 as is.
    float normalized(int x, int y, int c) const;

    // The image with rows in reverse order (GL reads bottom row first).
    Image flippedVertically() const;
    // A copy converted to another pixel type, normalising integer ranges (U8 <-> U16 <-> F32).
    Image converted(PixelType type) const;

private:
    int m_width = 0;
    int m_height = 0;
    int m_channels = 0;
    PixelType m_type = PixelType::U8;
    std::vector<std::byte> m_data;
};

} // namespace terrain
