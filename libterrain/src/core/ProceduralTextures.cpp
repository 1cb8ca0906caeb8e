#include "core/ProceduralTextures.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace terrain::detail {
namespace {

// A small deterministic hash so the textures are the same on every machine.
std::uint32_t hash(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

// Periodic value noise: lattice values repeat every `period` cells, so the texture tiles.
float periodicNoise(float x, float y, int period, std::uint32_t seed) {
    const int x0 = int(std::floor(x));
    const int y0 = int(std::floor(y));
    const float fx = x - float(x0);
    const float fy = y - float(y0);
    auto lattice = [&](int i, int j) {
        const auto pi = std::uint32_t(((i % period) + period) % period);
        const auto pj = std::uint32_t(((j % period) + period) % period);
        return float(hash(pi * 73856093U ^ pj * 19349663U ^ seed) & 0xffffU) / 65535.0f;
    };
    const float sx = fx * fx * (3.0f - 2.0f * fx);
    const float sy = fy * fy * (3.0f - 2.0f * fy);
    const float a = lattice(x0, y0) + (lattice(x0 + 1, y0) - lattice(x0, y0)) * sx;
    const float b = lattice(x0, y0 + 1) + (lattice(x0 + 1, y0 + 1) - lattice(x0, y0 + 1)) * sx;
    return a + (b - a) * sy;
}

float fbm(float u, float v, int octaves, std::uint32_t seed) {
    float sum = 0.0f;
    float amplitude = 0.5f;
    int period = 4;
    for (int o = 0; o < octaves; ++o) {
        sum += amplitude *
               periodicNoise(u * float(period), v * float(period), period, seed + std::uint32_t(o));
        amplitude *= 0.5f;
        period *= 2;
    }
    return sum;
}

// Periodic cellular noise (Worley): the distances to the nearest and second-nearest of one
// random point per cell, cells repeating every `period`; their difference is 0 on the borders
// between cells, which read as cracks.
struct Cells {
    float nearest;
    float second;
};
Cells periodicCells(float x, float y, int period, std::uint32_t seed) {
    const int cx = int(std::floor(x));
    const int cy = int(std::floor(y));
    Cells c{1e9f, 1e9f};
    for (int j = cy - 1; j <= cy + 1; ++j) {
        for (int i = cx - 1; i <= cx + 1; ++i) {
            const auto pi = std::uint32_t(((i % period) + period) % period);
            const auto pj = std::uint32_t(((j % period) + period) % period);
            const std::uint32_t h = hash(pi * 2246822519U ^ pj * 3266489917U ^ seed);
            const float px = float(i) + float(h & 0xffffU) / 65535.0f;
            const float py = float(j) + float(h >> 16) / 65535.0f;
            const float d = std::hypot(px - x, py - y);
            if (d < c.nearest) {
                c.second = c.nearest;
                c.nearest = d;
            } else if (d < c.second) {
                c.second = d;
            }
        }
    }
    return c;
}

std::uint8_t toByte(float v) {
    return std::uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
}

} // namespace

Image rippleTexture(int size, std::uint32_t seed) {
    Image image(size, size, 3, PixelType::U8);
    auto p = image.u8();
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const float u = float(x) / float(size);
            const float v = float(y) / float(size);
            const float n = fbm(u, v, 4, seed);
            // Bands of light where the noise crosses a level look like caustic ripples.
            const float ripple = 1.0f - std::abs(std::sin(n * 18.0f));
            const float light = 0.55f + 0.35f * n + 0.25f * ripple * ripple * ripple;
            std::uint8_t* px = &p[(std::size_t(y) * std::size_t(size) + std::size_t(x)) * 3];
            px[0] = toByte(0.25f * light);
            px[1] = toByte(0.55f * light);
            px[2] = toByte(0.75f * light);
        }
    }
    return image;
}

Image detailNoiseTexture(int size, std::uint32_t seed) {
    Image image(size, size, 3, PixelType::U8);
    auto p = image.u8();
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const float n = fbm(float(x) / float(size), float(y) / float(size), 5, seed);
            const std::uint8_t g = toByte(0.5f + (n - 0.5f) * 0.6f);
            std::uint8_t* px = &p[(std::size_t(y) * std::size_t(size) + std::size_t(x)) * 3];
            px[0] = px[1] = px[2] = g;
        }
    }
    return image;
}

Image waterNormalTexture(int size, std::uint32_t seed) {
    struct Wave {
        float kx, ky, amplitude, phase;
    };
    // Short waves in every direction, amplitude falling with frequency as a sea's spectrum does.
    constexpr int kWaves = 48;
    std::vector<Wave> waves;
    for (int i = 0; i < kWaves; ++i) {
        const std::uint32_t h = hash(seed * 2654435761U + std::uint32_t(i) * 40503U);
        const int kx = int(h % 17U) - 8;
        const int ky = int((h >> 8) % 17U) - 8;
        if (kx == 0 && ky == 0) {
            continue;
        }
        const float k = std::sqrt(float(kx * kx + ky * ky));
        const float phase = float((h >> 16) & 0xffffU) / 65535.0f * 6.2831853f;
        waves.push_back({float(kx), float(ky), 1.0f / (k * std::sqrt(k)), phase});
    }
    const auto count = std::size_t(size) * std::size_t(size);
    std::vector<float> height(count);
    std::vector<float> slopeU(count);
    std::vector<float> slopeV(count);
    float steepest = 1e-6f;
    float lo = 1e30f;
    float hi = -1e30f;
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const float u = float(x) / float(size);
            const float v = float(y) / float(size);
            float h = 0.0f;
            float su = 0.0f;
            float sv = 0.0f;
            for (const Wave& w : waves) {
                const float theta = 6.2831853f * (w.kx * u + w.ky * v) + w.phase;
                h += w.amplitude * std::cos(theta);
                const float d = -w.amplitude * 6.2831853f * std::sin(theta);
                su += d * w.kx;
                sv += d * w.ky;
            }
            const std::size_t i = std::size_t(y) * std::size_t(size) + std::size_t(x);
            height[i] = h;
            slopeU[i] = su;
            slopeV[i] = sv;
            steepest = std::max(steepest, std::hypot(su, sv));
            lo = std::min(lo, h);
            hi = std::max(hi, h);
        }
    }
    // The steepest ripple gets a slope of 1 (45 degrees); the renderer scales them down.
    Image image(size, size, 4, PixelType::U8);
    auto p = image.u8();
    for (std::size_t i = 0; i < count; ++i) {
        const float sx = slopeU[i] / steepest;
        const float sy = slopeV[i] / steepest;
        const float inv = 1.0f / std::sqrt(sx * sx + sy * sy + 1.0f);
        std::uint8_t* px = &p[i * 4];
        px[0] = toByte(0.5f - 0.5f * sx * inv);
        px[1] = toByte(0.5f - 0.5f * sy * inv);
        px[2] = toByte(0.5f + 0.5f * inv);
        px[3] = toByte((height[i] - lo) / std::max(hi - lo, 1e-6f));
    }
    return image;
}

const char* terrainLayerName(TerrainLayer layer) {
    switch (layer) {
    case TerrainLayer::Sand:
        return "sand";
    case TerrainLayer::Grass:
        return "grass";
    case TerrainLayer::Rock:
        return "rock";
    case TerrainLayer::Snow:
        return "snow";
    }
    return "?";
}

namespace {

// A layer's surface: its height in 0..1 and how much darker or brighter than its colour it is
// (-0.5..0.5), at tile coordinates u, v in 0..1.
struct LayerSample {
    float height;
    float shade;
};

LayerSample layerSample(TerrainLayer layer, float u, float v) {
    switch (layer) {
    case TerrainLayer::Sand: {
        // Wind ripples (a whole number of crests per tile, their phase bent by noise so they
        // meander) over fine grain.
        const float bend = fbm(u, v, 3, 101);
        const float ripple =
            0.5f + 0.5f * std::sin(6.2831853f * (2.0f * u + 7.0f * v) + 5.0f * bend);
        const float grain = periodicNoise(u * 128.0f, v * 128.0f, 128, 103);
        const float h = 0.6f * ripple * ripple + 0.4f * grain;
        return {h, 0.08f * (ripple - 0.5f) + 0.25f * (grain - 0.5f)};
    }
    case TerrainLayer::Grass: {
        // Clumps at a few scales; the gaps between them darker (soil and shade).
        const float clumps = fbm(u * 4.0f, v * 4.0f, 4, 201);
        const float blades = periodicNoise(u * 96.0f, v * 96.0f, 96, 203);
        const float h = 0.6f * clumps + 0.4f * blades;
        return {h, 0.9f * (h - 0.5f)};
    }
    case TerrainLayer::Rock: {
        // Weathered stone: ridged noise (sharp crests, rounded hollows) over rough fbm, split
        // here and there by faint cracks along cell borders whose lines are bent by the noise.
        float ridged = 0.0f;
        float amplitude = 0.5f;
        int period = 4;
        for (int o = 0; o < 4; ++o) {
            const float n =
                periodicNoise(u * float(period), v * float(period), period, std::uint32_t(305 + o));
            ridged += amplitude * (1.0f - std::abs(2.0f * n - 1.0f));
            amplitude *= 0.5f;
            period *= 2;
        }
        const float rough = fbm(u * 2.0f, v * 2.0f, 5, 303);
        const float warp = fbm(u, v, 2, 307) - 0.5f;
        const Cells c = periodicCells(u * 3.0f + warp, v * 3.0f - warp, 3, 301);
        const float crack = std::min((c.second - c.nearest) / 0.06f, 1.0f);
        const float grit = periodicNoise(u * 128.0f, v * 128.0f, 128, 309);
        const float h = (0.45f * ridged + 0.3f * rough + 0.25f * grit) * (0.7f + 0.3f * crack);
        return {h, 0.8f * (h - 0.4f)};
    }
    case TerrainLayer::Snow: {
        // Soft drifts with a faint crust.
        const float drift = fbm(u, v, 3, 401);
        const float crust = periodicNoise(u * 64.0f, v * 64.0f, 64, 403);
        const float h = 0.85f * drift + 0.15f * crust;
        return {h, 0.2f * (h - 0.5f)};
    }
    }
    return {0.5f, 0.0f};
}

// How steep each layer's bumps are: height 0..1 spans this many tile widths.
float layerBump(TerrainLayer layer) {
    switch (layer) {
    case TerrainLayer::Sand:
        return 0.008f;
    case TerrainLayer::Grass:
        return 0.02f;
    case TerrainLayer::Rock:
        return 0.03f;
    case TerrainLayer::Snow:
        return 0.01f;
    }
    return 0.0f;
}

} // namespace

Image terrainLayerTexture(TerrainLayer layer, int size) {
    const auto count = std::size_t(size) * std::size_t(size);
    std::vector<LayerSample> samples(count);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            samples[std::size_t(y) * std::size_t(size) + std::size_t(x)] =
                layerSample(layer, float(x) / float(size), float(y) / float(size));
        }
    }
    auto heightAt = [&](int x, int y) {
        x = (x + size) % size;
        y = (y + size) % size;
        return samples[std::size_t(y) * std::size_t(size) + std::size_t(x)].height;
    };
    // Height per texel step to slope: height 0..1 is `bump` tile widths, one step 1/size of one.
    const float toSlope = layerBump(layer) * float(size) * 0.5f;
    Image image(size, size, 4, PixelType::U8);
    auto p = image.u8();
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const float su = (heightAt(x + 1, y) - heightAt(x - 1, y)) * toSlope;
            const float sv = (heightAt(x, y + 1) - heightAt(x, y - 1)) * toSlope;
            const float inv = 1.0f / std::sqrt(su * su + sv * sv + 1.0f);
            const std::size_t i = std::size_t(y) * std::size_t(size) + std::size_t(x);
            std::uint8_t* px = &p[i * 4];
            px[0] = toByte(0.5f - 0.5f * su * inv);
            px[1] = toByte(0.5f - 0.5f * sv * inv);
            px[2] = toByte(0.5f + samples[i].shade);
            px[3] = toByte(samples[i].height);
        }
    }
    return image;
}

Image rainSprite(int size) {
    Image image(size, size, 4, PixelType::U8);
    auto p = image.u8();
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const float u = (float(x) + 0.5f) / float(size) * 2.0f - 1.0f;
            const float v = (float(y) + 0.5f) / float(size) * 2.0f - 1.0f;
            const float across = std::exp(-u * u * 6.0f);
            const float along = 1.0f - v * v;
            std::uint8_t* px = &p[(std::size_t(y) * std::size_t(size) + std::size_t(x)) * 4];
            px[0] = px[1] = px[2] = 255;
            px[3] = toByte(across * along);
        }
    }
    return image;
}

Image fogSprite(int size, std::uint32_t seed) {
    Image image(size, size, 4, PixelType::U8);
    auto p = image.u8();
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const float u = (float(x) + 0.5f) / float(size) * 2.0f - 1.0f;
            const float v = (float(y) + 0.5f) / float(size) * 2.0f - 1.0f;
            const float r2 = u * u + v * v;
            const float puff =
                std::exp(-r2 * 3.0f) *
                (0.75f + 0.5f * fbm(float(x) / float(size), float(y) / float(size), 4, seed));
            std::uint8_t* px = &p[(std::size_t(y) * std::size_t(size) + std::size_t(x)) * 4];
            px[0] = px[1] = px[2] = 255;
            px[3] = toByte(r2 < 1.0f ? puff * (1.0f - r2) : 0.0f);
        }
    }
    return image;
}

} // namespace terrain::detail
