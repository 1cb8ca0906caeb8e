#include "support/FoundationScene.hpp"
#include "support/GlTest.hpp"
#include "support/GoldenImage.hpp"

#include <terrain/EglContext.hpp>
#include <terrain/Error.hpp>
#include <terrain/OsMesaContext.hpp>

#include <set>

namespace terrain::test {
namespace {

using FoundationSceneGLTest = GlTest;

TEST_F(FoundationSceneGLTest, MatchesGolden) {
    const Image frame = renderFoundationScene(*context);
    EXPECT_TRUE(matchesGolden(frame, "foundation_scene", tag()));
}

TEST_F(FoundationSceneGLTest, RenderIsNotTrivial) {
    // Guards the golden itself: the frame has sky, both quads and shading, not one flat colour.
    const Image frame = renderFoundationScene(*context);
    const auto p = frame.u8();
    std::set<std::uint32_t> colours;
    for (std::size_t i = 0; i < p.size(); i += 4) {
        colours.insert(std::uint32_t(p[i]) << 16 | std::uint32_t(p[i + 1]) << 8 | p[i + 2]);
    }
    EXPECT_GT(colours.size(), 50u);
    const std::uint8_t* corner = &p[0];
    EXPECT_NEAR(corner[0], 89, 2); // sky 0.35, 0.55, 0.85
    EXPECT_NEAR(corner[2], 217, 2);
}

TEST(FoundationSceneAgreementTest, EglAndOsMesaAgree) {
    std::unique_ptr<GlContext> egl;
    std::unique_ptr<GlContext> osmesa;
    try {
        egl = std::make_unique<EglContext>(ContextDesc{.width = 128, .height = 96});
        osmesa = std::make_unique<OsMesaContext>(ContextDesc{.width = 128, .height = 96});
    } catch (const Error& e) {
        GTEST_SKIP() << "needs both back-ends: " << e.what();
    }
    const Image a = renderFoundationScene(*egl);
    const Image b = renderFoundationScene(*osmesa);
    const ImageDifference d = compareImages(a, b, 24);
    EXPECT_LE(d.meanDifference, 0.5);
    EXPECT_LE(d.outlierFraction, 0.001);
}

} // namespace
} // namespace terrain::test
