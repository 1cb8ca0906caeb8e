#include "support/GlTest.hpp"

#include <terrain/Error.hpp>

#include <cstdlib>

namespace terrain::test {
namespace {

bool backendsRequired() {
    const char* value = std::getenv("TERRAIN_REQUIRE_BACKENDS");
    return value != nullptr && std::string(value) == "1";
}

} // namespace

std::unique_ptr<GlContext> GlTest::makeContext(int w, int h) const {
    ContextDesc desc;
    desc.width = w;
    desc.height = h;
    desc.debug = true; // GL errors are counted, and TearDown fails on any
    return createHeadlessContext(desc);
}

void GlTest::SetUp() {
    try {
        context = makeContext(width, height);
        context->makeCurrent();
    } catch (const Error& error) {
        if (backendsRequired()) {
            FAIL() << "GL back-end required but unavailable: " << error.what();
        }
        GTEST_SKIP() << "GL back-end unavailable: " << error.what();
    }
}

void GlTest::TearDown() {
    if (context) {
        context->makeCurrent();
        context->checkGlErrors("the test");
        EXPECT_EQ(context->glErrorCount(), 0u)
            << "GL errors during the test; the last: " << context->lastGlError();
    }
    context.reset();
}

std::string GlTest::tag() const {
    return context ? toString(context->backend()) : "none";
}

} // namespace terrain::test
