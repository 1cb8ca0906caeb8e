#include "support/GlTest.hpp"

#include <terrain/Error.hpp>

#include <execinfo.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

namespace terrain::test {
namespace {

#if !defined(__SANITIZE_ADDRESS__)
// A crash in a GL test (once a segfault in the soak on a loaded CI machine, not seen again here)
// prints the stack before the process dies, so the log says where. Only async-signal-safe calls:
// backtrace() was made ready at install time, backtrace_symbols_fd writes without malloc.
void printStackAndDie(int signal) {
    static const char header[] = "\nfatal signal in a GL test; stack (module(+offset)):\n";
    (void)!write(STDERR_FILENO, header, sizeof header - 1);
    void* frames[64];
    const int depth = backtrace(frames, 64);
    backtrace_symbols_fd(frames, depth, STDERR_FILENO);
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

// AddressSanitizer has its own handler with a better report; this one is for the other builds.
const bool g_crashHandlerInstalled = [] {
    void* warmUp[1];
    backtrace(warmUp, 1); // loads libgcc's unwinder now, not inside the handler
    for (int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) {
        std::signal(signal, &printStackAndDie);
    }
    return true;
}();
#endif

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
        EXPECT_EQ(context->glErrorCount(), expectedGlErrors)
            << "GL errors during the test; the last: " << context->lastGlError();
    }
    context.reset();
}

std::filesystem::path GlTest::scratchDir(const std::string& name) const {
    return std::filesystem::temp_directory_path() /
           ("terrain-" + name + "-" + tag() + "-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

std::string GlTest::tag() const {
    return context ? toString(context->backend()) : "none";
}

} // namespace terrain::test
