#include "core/MipChain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <type_traits>
#include <utility>

namespace terrain::detail {

namespace {

// Which source texels one destination texel covers along an axis, and with what weights (they
// sum to 1): two for an even side, three for an odd one.
struct Footprint {
    int first = 0;
    int count = 0;
    std::array<float, 3> weight{};
};

std::vector<Footprint> footprints(int source, int destination) {
    std::vector<Footprint> out(static_cast<std::size_t>(destination));
    const double scale = double(source) / double(destination);
    for (int d = 0; d < destination; ++d) {
        const double a = d * scale;
        const double b = (d + 1) * scale;
        Footprint& f = out[std::size_t(d)];
        f.first = int(std::floor(a));
        const int last = std::min(source - 1, int(std::ceil(b)) - 1);
        f.count = last - f.first + 1;
        for (int k = 0; k < f.count; ++k) {
            const double lo = std::max(a, double(f.first + k));
            const double hi = std::min(b, double(f.first + k + 1));
            f.weight[std::size_t(k)] = float((hi - lo) / scale);
        }
    }
    return out;
}

float srgbToLinear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// sRGB bytes to linear light and back, made once.
struct SrgbTables {
    std::array<float, 256> decode{}; // sRGB byte -> linear
    // encode[k]: the linear value halfway (in sRGB) between bytes k and k + 1, so a linear value
    // encodes to the number of thresholds at or below it: round(sRGB(v) * 255), without a pow.
    std::array<float, 255> encode{};

    SrgbTables() {
        for (int v = 0; v < 256; ++v) {
            decode[std::size_t(v)] = srgbToLinear(float(v) / 255.0f);
        }
        for (int k = 0; k < 255; ++k) {
            encode[std::size_t(k)] = srgbToLinear((float(k) + 0.5f) / 255.0f);
        }
    }
};

const SrgbTables& srgbTables() {
    static const SrgbTables tables;
    return tables;
}

// Stored values to the values averaged (linear light for sRGB colour) and back.
template <typename T>
struct Channels {
    int channels;
    bool srgb; // 8-bit only
    const SrgbTables& tables = srgbTables();

    bool isColour(int c) const { return srgb && c < 3; }
    float toAveraged(T v, int c) const {
        if constexpr (sizeof(T) == 1) {
            if (isColour(c)) {
                return tables.decode[v];
            }
        }
        return float(v);
    }
    T toStored(float v, int c) const {
        if constexpr (std::is_floating_point_v<T>) {
            return v;
        } else {
            if (sizeof(T) == 1 && isColour(c)) {
                const auto& e = tables.encode;
                return T(std::upper_bound(e.begin(), e.end(), v) - e.begin());
            }
            constexpr float kMax = float(std::numeric_limits<T>::max());
            return T(std::clamp(std::lround(v), 0L, long(kMax)));
        }
    }
};

template <typename T>
void filter(std::span<const T> src, int sw, int sh, std::span<T> dst, int dw, int dh,
            const Channels<T>& ch) {
    const auto across = footprints(sw, dw);
    const auto down = footprints(sh, dh);
    const int c = ch.channels;
    // One source row filtered across, per row of the footprint (at most three).
    std::array<std::vector<float>, 3> rows;
    for (auto& r : rows) {
        r.resize(std::size_t(dw) * std::size_t(c));
    }
    for (int y = 0; y < dh; ++y) {
        const Footprint& fy = down[std::size_t(y)];
        for (int k = 0; k < fy.count; ++k) {
            const T* in = src.data() + std::size_t(fy.first + k) * std::size_t(sw) * std::size_t(c);
            float* out = rows[std::size_t(k)].data();
            for (int x = 0; x < dw; ++x) {
                const Footprint& fx = across[std::size_t(x)];
                for (int ci = 0; ci < c; ++ci) {
                    float sum = 0.0f;
                    for (int t = 0; t < fx.count; ++t) {
                        const T v =
                            in[std::size_t(fx.first + t) * std::size_t(c) + std::size_t(ci)];
                        sum += fx.weight[std::size_t(t)] * ch.toAveraged(v, ci);
                    }
                    out[std::size_t(x) * std::size_t(c) + std::size_t(ci)] = sum;
                }
            }
        }
        T* out = dst.data() + std::size_t(y) * std::size_t(dw) * std::size_t(c);
        for (std::size_t i = 0; i < std::size_t(dw) * std::size_t(c); ++i) {
            float sum = 0.0f;
            for (int k = 0; k < fy.count; ++k) {
                sum += fy.weight[std::size_t(k)] * rows[std::size_t(k)][i];
            }
            out[i] = ch.toStored(sum, int(i % std::size_t(c)));
        }
    }
}

} // namespace

Image nextMipLevel(const Image& level, bool srgb) {
    const int w = std::max(1, level.width() / 2);
    const int h = std::max(1, level.height() / 2);
    Image next(w, h, level.channels(), level.pixelType());
    switch (level.pixelType()) {
    case PixelType::U8:
        filter(level.u8(), level.width(), level.height(), next.u8(), w, h,
               Channels<std::uint8_t>{level.channels(), srgb});
        break;
    case PixelType::U16:
        filter(level.u16(), level.width(), level.height(), next.u16(), w, h,
               Channels<std::uint16_t>{level.channels(), false});
        break;
    case PixelType::F32:
        filter(level.f32(), level.width(), level.height(), next.f32(), w, h,
               Channels<float>{level.channels(), false});
        break;
    }
    return next;
}

std::vector<Image> mipChainBelow(const Image& level0, bool srgb) {
    std::vector<Image> levels;
    while (true) {
        const Image& last = levels.empty() ? level0 : levels.back();
        if (last.width() <= 1 && last.height() <= 1) {
            return levels;
        }
        Image next = nextMipLevel(last, srgb);
        levels.push_back(std::move(next));
    }
}

} // namespace terrain::detail
