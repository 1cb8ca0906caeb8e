#include "export/GltfImages.hpp"

#include <terrain/Error.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

namespace terrain::detail {
namespace {

std::vector<std::uint8_t> readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw Error(ErrorCode::Io, "image '" + path.string() + "': cannot be read");
    }
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool startsWith(const std::vector<std::uint8_t>& bytes, std::initializer_list<std::uint8_t> magic) {
    return bytes.size() >= magic.size() && std::equal(magic.begin(), magic.end(), bytes.begin());
}

float smoothstep(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

glm::vec3 mix(const glm::vec3& a, const glm::vec3& b, float t) {
    return a + (b - a) * t;
}

} // namespace

EncodedImage encodePng(const Image& image) {
    const Image* source = &image;
    Image converted;
    if (image.pixelType() != PixelType::U8) {
        converted = image.converted(PixelType::U8);
        source = &converted;
    }
    // In memory: no scratch file, so nothing to clean up and no error naming a file the user
    // never asked for.
    const std::vector<std::byte> png = source->encode("png");
    std::vector<std::uint8_t> bytes(png.size());
    std::memcpy(bytes.data(), png.data(), png.size());
    return {std::move(bytes), "image/png", ".png"};
}

EncodedImage encodeImageFile(const std::filesystem::path& source) {
    std::vector<std::uint8_t> bytes = readFile(source);
    if (startsWith(bytes, {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a})) {
        return {std::move(bytes), "image/png", ".png"};
    }
    if (startsWith(bytes, {0xff, 0xd8, 0xff})) {
        return {std::move(bytes), "image/jpeg", ".jpg"};
    }
    return encodePng(Image::load(source));
}

float srgbToLinear(float v) {
    return std::pow(std::clamp(v, 0.0f, 1.0f), 2.2f);
}

glm::vec3 averageLinearColour(const Image& image) {
    glm::dvec3 sum(0.0);
    const int channels = image.channels();
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            for (int c = 0; c < 3; ++c) {
                // Grey images repeat their one channel.
                sum[c] += srgbToLinear(image.normalized(x, y, std::min(c, channels - 1)));
            }
        }
    }
    const double n = std::max(1.0, double(image.width()) * double(image.height()));
    return glm::vec3(sum / n);
}

glm::vec3 proceduralColourSrgb(float height, float slope, float coastHeight, float snowHeight) {
    const glm::vec3 sand(0.76f, 0.70f, 0.50f);
    const glm::vec3 grass(0.20f, 0.42f, 0.12f);
    const glm::vec3 rock(0.42f, 0.38f, 0.34f);
    const glm::vec3 snow(0.92f, 0.94f, 0.97f);
    glm::vec3 c = mix(sand, grass, smoothstep(coastHeight - 0.05f, coastHeight + 0.15f, height));
    c = mix(c, rock, smoothstep(0.35f, 0.6f, slope));
    c = mix(c, snow,
            smoothstep(snowHeight - 0.1f, snowHeight + 0.2f, height) *
                (1.0f - smoothstep(0.5f, 0.8f, slope)));
    return c;
}

} // namespace terrain::detail
