#include <terrain/Error.hpp>
#include <terrain/Image.hpp>

#include "core/AtomicFile.hpp"
#include "core/BmpStructure.hpp"
#include "core/ByteReader.hpp"
#include "core/ExrStructure.hpp"
#include "core/HugePages.hpp"
#include "core/MemoryReadProxy.hpp"
#include "core/PngStructure.hpp"
#include "core/TiffStructure.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>
#include <fcntl.h>
#include <limits>
#include <new>
#include <unistd.h>

namespace terrain {
namespace {

OIIO::TypeDesc toOiio(PixelType type) {
    switch (type) {
    case PixelType::U8:
        return OIIO::TypeDesc::UINT8;
    case PixelType::U16:
        return OIIO::TypeDesc::UINT16;
    case PixelType::F32:
        return OIIO::TypeDesc::FLOAT;
    }
    return OIIO::TypeDesc::UINT8;
}

// Integer files keep their depth; everything else (half, float, 32-bit int, signed) is read as
// float.
PixelType fromOiio(OIIO::TypeDesc format) {
    if (format == OIIO::TypeDesc::UINT8) {
        return PixelType::U8;
    }
    if (format == OIIO::TypeDesc::UINT16) {
        return PixelType::U16;
    }
    return PixelType::F32;
}

// OpenImageIO joins the messages of its plugins with newlines; an Error is one line (the tools
// print it as their one-line message), so they are joined with "; " instead.
std::string describeOiioError(const std::string& message) {
    std::string out;
    for (const char c : message) {
        if (c == '\n') {
            if (!out.empty() && out.back() != ' ') {
                out += "; ";
            }
        } else {
            out += c;
        }
    }
    while (!out.empty() && (out.back() == ' ' || out.back() == ';')) {
        out.pop_back();
    }
    return out.empty() ? std::string("unknown OpenImageIO error") : out;
}

template <class T>
std::span<T> typedView(std::span<std::byte> bytes) {
    return {reinterpret_cast<T*>(bytes.data()), bytes.size() / sizeof(T)};
}
template <class T>
std::span<const T> typedView(std::span<const std::byte> bytes) {
    return {reinterpret_cast<const T*>(bytes.data()), bytes.size() / sizeof(T)};
}

Image readOpenImage(OIIO::ImageInput* input, const std::string& name,
                    const ImageLoadOptions& options);
void checkStructure(const detail::ByteReader& bytes, const std::string& name,
                    const ImageLoadOptions& options);

// Runs `read` (the OpenImageIO part of a load) so that what a reader throws is an Error naming
// the image: the readers are third-party code, and one that throws (std::length_error from a
// header our walks do not know, std::bad_alloc) must not escape as anything else.
template <class Read>
Image readingWith(const std::string& name, Read&& read) {
    try {
        return read();
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw Error(ErrorCode::LimitExceeded,
                    "image '" + name + "': out of memory while its reader decoded it");
    } catch (const std::exception& e) {
        throw Error(ErrorCode::BadData,
                    "image '" + name + "': its reader failed (corrupt file?): " + e.what());
    }
}

} // namespace

const char* toString(PixelType type) {
    switch (type) {
    case PixelType::U8:
        return "8-bit";
    case PixelType::U16:
        return "16-bit";
    case PixelType::F32:
        return "float";
    }
    return "unknown";
}

Image::Image(int width, int height, int channels, PixelType type)
    : m_width(width)
    , m_height(height)
    , m_channels(channels)
    , m_type(type) {
    if (width < 0 || height < 0) {
        throw Error(ErrorCode::BadData, "Image: size " + std::to_string(width) + "x" +
                                            std::to_string(height) + " is negative");
    }
    if (channels < 1 || channels > 4) {
        throw Error(ErrorCode::BadData, "Image: " + std::to_string(channels) +
                                            " channels requested; 1 to 4 are supported");
    }
    // On huge pages where large (a decoded 4097^2 16-bit heightmap: 32 MiB, written once).
    m_data = detail::hugePageVector<std::byte>(std::size_t(width) * std::size_t(height) *
                                               std::size_t(channels) * bytesPerChannel(type));
}

Image Image::load(const std::filesystem::path& path, const ImageLoadOptions& options) {
    const std::string name = path.string();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        throw Error(ErrorCode::Io, "image '" + name + "': file does not exist");
    }
    if (std::filesystem::is_directory(path, ec)) {
        throw Error(ErrorCode::Io, "image '" + name + "': is a directory, not an image file");
    }
    if (std::filesystem::file_size(path, ec) == 0 && !ec) {
        throw Error(ErrorCode::BadData, "image '" + name + "': file is empty (0 bytes)");
    }
    checkStructure(detail::ByteReader(path), name, options);
    return readingWith(name, [&] {
        // Keep alpha as stored: by default OpenImageIO premultiplies it, which would change
        // colours.
        OIIO::ImageSpec config;
        config.attribute("oiio:UnassociatedAlpha", 1);
        auto input = OIIO::ImageInput::open(name, &config);
        if (!input) {
            throw Error(ErrorCode::BadData, "image '" + name + "': cannot be read as an image: " +
                                                describeOiioError(OIIO::geterror()));
        }
        return readOpenImage(input.get(), name, options);
    });
}

Image Image::loadFromMemory(std::span<const std::byte> bytes, std::string_view format,
                            const ImageLoadOptions& options) {
    const std::string name = std::string(format) + " data in memory";
    if (bytes.empty()) {
        throw Error(ErrorCode::BadData, "image '" + name + "': no bytes (0 bytes)");
    }
    checkStructure(detail::ByteReader(bytes), name, options);
    // OpenImageIO picks a reader by extension and cannot sniff bytes in memory, so the format is
    // named. The extension alone is passed: given a file name, create() would look for the file.
    std::string extension = std::filesystem::path(format).extension().string();
    extension = extension.empty() ? std::string(format) : extension;
    if (!extension.empty() && extension.front() == '.') {
        extension.erase(0, 1);
    }
    auto input = extension.empty() ? nullptr : OIIO::ImageInput::create(extension);
    if (!input) {
        throw Error(ErrorCode::BadData,
                    "image '" + name + "': no reader for this format (name an extension such " +
                        "as png, tif, exr): " + describeOiioError(OIIO::geterror()));
    }
    if (!input->supports("ioproxy")) {
        throw Error(ErrorCode::BadData,
                    "image '" + name + "': the " + input->format_name() +
                        " reader reads files only, not memory; use Image::load");
    }
    detail::MemoryReadProxy memory(bytes);
    return readingWith(name, [&] {
        OIIO::ImageSpec config;
        config.attribute("oiio:UnassociatedAlpha", 1); // as in load()
        OIIO::ImageSpec opened;
        if (!input->set_ioproxy(&memory) || !input->open(extension, opened, config)) {
            throw Error(ErrorCode::BadData, "image '" + name + "': cannot be read as an image: " +
                                                describeOiioError(input->geterror()));
        }
        return readOpenImage(input.get(), name, options);
    });
}

namespace {

// Where an exceeded limit is raised: the caller's own setting when it named one.
std::string limitText(const ImageLoadOptions& options, const char* field) {
    return "raise " +
           (options.limitSetting.empty() ? std::string(field) : std::string(options.limitSetting));
}

// What the file's own structure says before a decoder sees it: libpng prints to stderr on a
// truncated PNG, and OpenEXR allocates whatever its headers claim.
void checkStructure(const detail::ByteReader& bytes, const std::string& name,
                    const ImageLoadOptions& options) {
    std::string problem = detail::pngStructureProblem(bytes);
    const detail::HeaderClaims exr =
        problem.empty() ? detail::exrStructure(bytes) : detail::HeaderClaims{};
    problem = problem.empty() ? exr.problem : problem;
    const detail::HeaderClaims bmp =
        problem.empty() ? detail::bmpStructure(bytes) : detail::HeaderClaims{};
    problem = problem.empty() ? bmp.problem : problem;
    const detail::HeaderClaims tiff = detail::tiffStructure(bytes);
    if (!problem.empty()) {
        throw Error(ErrorCode::BadData,
                    "image '" + name +
                        "': pixel data cannot be read (truncated or corrupt?): " + problem);
    }
    // A header's claim over the limit is refused; its message reads `before` <n> MiB `after`.
    auto refuseOver = [&](std::uint64_t claimed, const std::string& before,
                          const std::string& after) {
        if (claimed > options.maxBytes) {
            throw Error(ErrorCode::LimitExceeded,
                        "image '" + name + "': " + before + std::to_string(claimed >> 20) + " MiB" +
                            after + ", over the limit of " +
                            std::to_string(options.maxBytes >> 20) + " MiB (" +
                            limitText(options, "ImageLoadOptions::maxBytes") + ")");
        }
    };
    refuseOver(exr.bufferBytes, "its EXR headers need a buffer of ",
               " (the image in all its channels, or one tile or block of lines)");
    refuseOver(bmp.bufferBytes, "its BMP header claims ", " of pixels");
    refuseOver(tiff.bufferBytes,
               "its TIFF directory's RowsPerStrip, past the image's rows, sizes a ",
               " read buffer");
}

// The header checks and the pixels of an opened reader (on a file or on memory).
Image readOpenImage(OIIO::ImageInput* input, const std::string& name,
                    const ImageLoadOptions& options) {
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
        throw Error(ErrorCode::BadData, "image '" + name + "': header gives an empty image (" +
                                            std::to_string(spec.width) + "x" +
                                            std::to_string(spec.height) + ", " +
                                            std::to_string(spec.nchannels) + " channels)");
    }
    const auto pixels = std::uint64_t(spec.width) * std::uint64_t(spec.height);
    if (options.maxPixels != 0 && pixels > options.maxPixels) {
        throw Error(ErrorCode::LimitExceeded,
                    "image '" + name + "': " + std::to_string(spec.width) + "x" +
                        std::to_string(spec.height) + " is " + std::to_string(pixels) +
                        " pixels, over the limit of " + std::to_string(options.maxPixels) + " (" +
                        limitText(options, "ImageLoadOptions::maxPixels") + ")");
    }
    const int channels = std::min(spec.nchannels, 4);
    const PixelType type = fromOiio(spec.format);
    // Every channel the file stores counts, not only the four kept: the readers decode whole
    // pixels into scratch buffers (a 473-byte TIFF claiming 297 channels made OpenImageIO copy
    // 311 MB through one, seconds under the fuzzers' sanitizers).
    const double bytes = double(spec.width) * double(spec.height) * double(spec.nchannels) *
                         double(bytesPerChannel(type));
    if (bytes > double(options.maxBytes)) {
        const std::string all =
            spec.nchannels > 4 ? " (all " + std::to_string(spec.nchannels) + " channels)" : "";
        throw Error(ErrorCode::LimitExceeded,
                    "image '" + name + "': " + std::to_string(spec.width) + "x" +
                        std::to_string(spec.height) + all + " would need " +
                        std::to_string(std::uint64_t(bytes / (1 << 20))) +
                        " MiB, over the limit of " + std::to_string(options.maxBytes >> 20) +
                        " MiB (" + limitText(options, "ImageLoadOptions::maxBytes") + ")");
    }
    Image image(spec.width, spec.height, channels, type);
    // A truncated TIFF reads "successfully": the missing strips come back as zeros and the
    // reader's only sign is the error text it leaves, so that text fails the read too.
    // UNKNOWN (the file's own type) lets OpenImageIO read straight into our buffer; naming a type,
    // even the same one, makes it convert through a new 64 MB scratch buffer on every call.
    const bool native = toOiio(type) == spec.format && spec.channelformats.empty();
    const OIIO::TypeDesc format = native ? OIIO::TypeDesc::UNKNOWN : toOiio(type);
    // In bands of rows, the reader's errors taken after each: OpenImageIO's TIFF reader appends
    // one message per failing scanline and aborts the process once they pass 16 MB (a 143-byte
    // TIFF of many broken rows did), so the first broken band ends the read instead.
    const std::size_t rowBytes =
        std::size_t(spec.width) * std::size_t(channels) * bytesPerChannel(type);
    const int tileRows = spec.tile_width > 0 ? std::max(1, spec.tile_height) : 1;
    int bandRows = int(std::clamp<std::size_t>(
        (std::size_t(8) << 20) / std::max<std::size_t>(rowBytes, 1), 1, 4096));
    bandRows = std::max(tileRows, bandRows / tileRows * tileRows);
    for (int row = 0; row < spec.height; row += bandRows) {
        const int y0 = spec.y + row;
        const int y1 = spec.y + std::min(spec.height, row + bandRows);
        std::byte* out = image.bytes().data() + std::size_t(row) * rowBytes;
        const bool read =
            spec.tile_width > 0
                ? input->read_tiles(0, 0, spec.x, spec.x + spec.width, y0, y1, spec.z,
                                    spec.z + std::max(1, spec.depth), 0, channels, format, out)
                : input->read_scanlines(0, 0, y0, y1, spec.z, 0, channels, format, out);
        const std::string readError = input->geterror();
        if (!read || !readError.empty()) {
            throw Error(ErrorCode::BadData,
                        "image '" + name +
                            "': pixel data cannot be read (truncated or corrupt?): " +
                            describeOiioError(readError));
        }
    }
    input->close();
    return image;
}

} // namespace

namespace {

// Writes all of `bytes` to `path`, reporting the first failed write (EFBIG, ENOSPC, EIO...).
// Opens `target` on `output` (a file, or the memory its ioproxy holds), writes the image's pixels
// unpremultiplied and closes it. Returns "" when written, else what failed.
std::string writePixels(OIIO::ImageOutput& output, const std::string& target, const Image& image) {
    OIIO::ImageSpec spec(image.width(), image.height(), image.channels(),
                         toOiio(image.pixelType()));
    spec.attribute("oiio:UnassociatedAlpha", 1); // our pixels are not premultiplied
    if (!output.open(target, spec)) {
        return "cannot be written: " + describeOiioError(output.geterror());
    }
    if (!output.write_image(toOiio(image.pixelType()), image.bytes().data())) {
        const std::string why = output.geterror();
        output.close();
        return "writing failed: " + describeOiioError(why);
    }
    if (!output.close()) {
        return "writing failed: " + describeOiioError(output.geterror());
    }
    return "";
}

void writeAll(const std::filesystem::path& path, std::span<const unsigned char> bytes,
              const std::string& name) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) {
        throw Error(ErrorCode::BadData,
                    "image '" + name + "': cannot be written: " + std::strerror(errno));
    }
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            const int writeErrno = n < 0 ? errno : EIO;
            ::close(fd);
            throw Error(ErrorCode::Io,
                        "image '" + name + "': writing failed: " + std::strerror(writeErrno));
        }
        done += std::size_t(n);
    }
    if (::close(fd) != 0) {
        throw Error(ErrorCode::Io, "image '" + name + "': writing failed: " + std::strerror(errno));
    }
}

} // namespace

void Image::save(const std::filesystem::path& path) const {
    const std::string name = path.string();
    if (empty()) {
        throw Error(ErrorCode::BadData, "image '" + name + "': cannot save an empty image");
    }
    auto output = OIIO::ImageOutput::create(name);
    if (!output) {
        throw Error(ErrorCode::BadData, "image '" + name +
                                            "': no writer for this file extension: " +
                                            describeOiioError(OIIO::geterror()));
    }
    AtomicFile file(path);
    // OpenImageIO's PNG writer does not notice failed writes (a full disk leaves a cut file and
    // reports success), so writers that can encode into memory do, and the bytes are written
    // here with every write checked. The others (TIFF, EXR) report failed writes themselves.
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput memory(encoded);
    const bool inMemory = output->supports("ioproxy") != 0 && output->set_ioproxy(&memory);
    if (const std::string why = writePixels(*output, file.temporaryPath().string(), *this);
        !why.empty()) {
        throw Error(ErrorCode::BadData, "image '" + name + "': " + why);
    }
    if (inMemory) {
        writeAll(file.temporaryPath(), encoded, name);
    }
    file.commit();
}

std::vector<std::byte> Image::encode(std::string_view format) const {
    const std::string extension = std::string(format).find('.') == std::string::npos
                                      ? "." + std::string(format)
                                      : std::filesystem::path(format).extension().string();
    const std::string name = std::string(format) + " encoding in memory";
    if (empty()) {
        throw Error(ErrorCode::BadData, "image (" + name + "): cannot encode an empty image");
    }
    auto output = OIIO::ImageOutput::create("memory" + extension);
    if (!output) {
        throw Error(ErrorCode::BadData, "image (" + name + "): no writer for '" +
                                            std::string(format) +
                                            "': " + describeOiioError(OIIO::geterror()));
    }
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput memory(encoded);
    if (output->supports("ioproxy") == 0 || !output->set_ioproxy(&memory)) {
        throw Error(ErrorCode::BadData,
                    "image (" + name + "): the " + std::string(format) +
                        " writer writes files only, not memory; use Image::save");
    }
    if (const std::string why = writePixels(*output, "memory" + extension, *this); !why.empty()) {
        throw Error(ErrorCode::BadData, "image (" + name + "): " + why);
    }
    std::vector<std::byte> out(encoded.size());
    std::memcpy(out.data(), encoded.data(), encoded.size());
    return out;
}

std::span<std::uint8_t> Image::u8() {
    if (m_type != PixelType::U8) {
        throw Error(ErrorCode::BadData,
                    "Image::u8: image holds " + std::string(toString(m_type)) + " pixels");
    }
    return typedView<std::uint8_t>(bytes());
}
std::span<const std::uint8_t> Image::u8() const {
    return const_cast<Image*>(this)->u8();
}
std::span<std::uint16_t> Image::u16() {
    if (m_type != PixelType::U16) {
        throw Error(ErrorCode::BadData,
                    "Image::u16: image holds " + std::string(toString(m_type)) + " pixels");
    }
    return typedView<std::uint16_t>(bytes());
}
std::span<const std::uint16_t> Image::u16() const {
    return const_cast<Image*>(this)->u16();
}
std::span<float> Image::f32() {
    if (m_type != PixelType::F32) {
        throw Error(ErrorCode::BadData,
                    "Image::f32: image holds " + std::string(toString(m_type)) + " pixels");
    }
    return typedView<float>(bytes());
}
std::span<const float> Image::f32() const {
    return const_cast<Image*>(this)->f32();
}

float Image::normalized(int x, int y, int c) const {
    const std::size_t i =
        (std::size_t(y) * std::size_t(m_width) + std::size_t(x)) * std::size_t(m_channels) +
        std::size_t(c);
    switch (m_type) {
    case PixelType::U8:
        return float(std::to_integer<std::uint8_t>(m_data[i])) / 255.0f;
    case PixelType::U16: {
        std::uint16_t v;
        std::memcpy(&v, m_data.data() + i * 2, 2);
        return float(v) / 65535.0f;
    }
    case PixelType::F32: {
        float v;
        std::memcpy(&v, m_data.data() + i * 4, 4);
        return v;
    }
    }
    return 0.0f;
}

Image Image::flippedVertically() const {
    Image out(m_width, m_height, m_channels, m_type);
    const std::size_t row =
        std::size_t(m_width) * std::size_t(m_channels) * bytesPerChannel(m_type);
    for (int y = 0; y < m_height; ++y) {
        std::memcpy(out.m_data.data() + std::size_t(m_height - 1 - y) * row,
                    m_data.data() + std::size_t(y) * row, row);
    }
    return out;
}

Image Image::converted(PixelType type) const {
    Image out(m_width, m_height, m_channels, type);
    const std::size_t count =
        std::size_t(m_width) * std::size_t(m_height) * std::size_t(m_channels);
    for (std::size_t i = 0; i < count; ++i) {
        const int c = int(i % std::size_t(m_channels));
        const std::size_t p = i / std::size_t(m_channels);
        const float v = normalized(int(p % std::size_t(m_width)), int(p / std::size_t(m_width)), c);
        switch (type) {
        case PixelType::U8:
            out.m_data[i] = std::byte(std::uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f));
            break;
        case PixelType::U16: {
            const auto q = std::uint16_t(std::clamp(v, 0.0f, 1.0f) * 65535.0f + 0.5f);
            std::memcpy(out.m_data.data() + i * 2, &q, 2);
            break;
        }
        case PixelType::F32:
            std::memcpy(out.m_data.data() + i * 4, &v, 4);
            break;
        }
    }
    return out;
}

} // namespace terrain
