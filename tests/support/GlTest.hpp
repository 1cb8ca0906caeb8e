#pragma once

#include <terrain/GlContext.hpp>
#include <terrain/HeadlessContext.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace terrain::test {

// A fixture with a headless context on the back-end named by TERRAIN_GL_BACKEND (egl or osmesa;
// ctest runs the GL tests once per back-end). A back-end that is absent skips the test with the
// reason, unless TERRAIN_REQUIRE_BACKENDS=1 (CI) makes that a failure. Contexts are made with
// debug output on, and a test fails when its context saw any GL error (GlContext::glErrorCount);
// ctest also runs the GL tests with TERRAIN_GL_POLL_ERRORS=1, the glGetError path.
class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    // Creates another context on the same back-end (e.g. a second size or a second scene).
    std::unique_ptr<GlContext> makeContext(int width, int height) const;
    // "egl" or "osmesa": names output files so the back-ends' renders sit side by side.
    std::string tag() const;
    // A folder path of the test's own under the system's temporary folder (not created):
    // "terrain-<name>-<tag>-<pid>-<test>". ctest runs the GL tests on both back-ends at once, and
    // a developer may run two builds' suites together, so a name without the back-end and the
    // process would be shared, and one run would remove another's files.
    std::filesystem::path scratchDir(const std::string& name) const;

    std::unique_ptr<GlContext> context;
    // GL errors the test provoked on purpose and checked (e.g. a driver's out-of-memory);
    // TearDown fails on any beyond them.
    std::uint64_t expectedGlErrors = 0;
    int width = 128;
    int height = 96;
};

} // namespace terrain::test
