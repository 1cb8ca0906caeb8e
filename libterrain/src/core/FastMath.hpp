#pragma once

#include <bit>
#include <cstdint>

namespace terrain::detail {

// Beyond this |x| the Cody-Waite reduction below loses exactness (j * kPiOver2Hi stops being
// exact); the wave code keeps its arguments far below it by reducing w t in double first.
inline constexpr float kFastSinCosMaxArgument = 65536.0f;

// sin(x) and cos(x) in float, branch-free so that a loop over arrays of x vectorises (std::sin
// and std::cos are calls the compiler cannot vectorise). Reduction by pi/2 in three parts
// (Cody-Waite) and the Cephes minimax polynomials on [-pi/4, pi/4]: absolute error below 1e-6 of
// std for |x| <= kFastSinCosMaxArgument (tests/cpu/GerstnerWavesTest.cpp measures it).
inline void fastSinCos(float x, float& sinOut, float& cosOut) {
    constexpr float kTwoOverPi = 0.636619772367581343f;
    // Adding and subtracting 1.5 * 2^23 rounds to the nearest integer without a call.
    constexpr float kRoundMagic = 12582912.0f;
    constexpr float kPiOver2Hi = 1.5703125f; // 8 significant bits: j * kPiOver2Hi is exact
    constexpr float kPiOver2Mid = 4.837512969970703125e-4f;
    constexpr float kPiOver2Lo = 7.54978995489188216e-8f;
    const float j = (x * kTwoOverPi + kRoundMagic) - kRoundMagic;
    const auto quadrant = static_cast<std::int32_t>(j);
    float r = x - j * kPiOver2Hi;
    r = r - j * kPiOver2Mid;
    r = r - j * kPiOver2Lo;
    const float r2 = r * r;
    const float sinR =
        r + r * r2 * (-1.6666654611e-1f + r2 * (8.3321608736e-3f + r2 * -1.9515295891e-4f));
    const float cosR =
        1.0f - 0.5f * r2 +
        r2 * r2 *
            (4.166664568298827e-2f + r2 * (-1.388731625493765e-3f + r2 * 2.443315711809948e-5f));
    // x = j pi/2 + r: odd quadrants swap sin and cos; the sign bits follow the quadrant.
    const bool swap = (quadrant & 1) != 0;
    const float s = swap ? cosR : sinR;
    const float c = swap ? sinR : cosR;
    const auto sinSign = static_cast<std::uint32_t>(quadrant & 2) << 30;
    const auto cosSign = static_cast<std::uint32_t>((quadrant + 1) & 2) << 30;
    sinOut = std::bit_cast<float>(std::bit_cast<std::uint32_t>(s) ^ sinSign);
    cosOut = std::bit_cast<float>(std::bit_cast<std::uint32_t>(c) ^ cosSign);
}

// 1 / sqrt(v) for v > 0 (normal floats), branch-free so that it vectorises: std::sqrt is a call
// with an errno path unless -fno-math-errno, which blocks vectorising the loop around it. The
// bit-level first guess (Lomont's constant, 0.2% error) and three Newton steps leave a relative
// error below 1e-7 (tests/cpu/GerstnerWavesTest.cpp measures it).
inline float fastInverseSqrt(float v) {
    float y = std::bit_cast<float>(0x5f375a86u - (std::bit_cast<std::uint32_t>(v) >> 1));
    y = y * (1.5f - 0.5f * v * y * y);
    y = y * (1.5f - 0.5f * v * y * y);
    // The last step as a correction added to y: it rounds to exactly 1 for v = 1 (a flat
    // surface's normal stays exactly (0, 1, 0)) and halves the error.
    y = y + y * (0.5f - 0.5f * v * y * y);
    return y;
}

} // namespace terrain::detail
