// The required GL entry points are exactly those the library calls: a driver is refused for a
// missing entry point only when libterrain would call it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(GlEntryPoint, RequiredAreExactlyTheOnesTheLibraryCalls) {
    const fs::path src = fs::path(TERRAIN_SOURCE_DIR) / "libterrain" / "src";
    const std::string list = readAll(src / "gl" / "GlFunctionList.inc");
    std::set<std::string> required;
    std::set<std::string> optional;
    const std::regex entry(R"(TERRAIN_GL_FN(_OPTIONAL)?\(\w+, (gl\w+)\))");
    for (auto it = std::sregex_iterator(list.begin(), list.end(), entry);
         it != std::sregex_iterator(); ++it) {
        ((*it)[1].matched ? optional : required).insert((*it)[2].str());
    }
    ASSERT_GT(required.size(), 50u);
    std::string code;
    for (const auto& file : fs::recursive_directory_iterator(src)) {
        const std::string name = file.path().filename().string();
        if ((file.path().extension() == ".cpp" || file.path().extension() == ".hpp") &&
            name.rfind("GlFunction", 0) != 0) {
            code += readAll(file.path());
        }
    }
    // Every gl* identifier in the sources, found once.
    std::set<std::string> used;
    const std::regex identifier(R"(\bgl[A-Z]\w*)");
    for (auto it = std::sregex_iterator(code.begin(), code.end(), identifier);
         it != std::sregex_iterator(); ++it) {
        used.insert(it->str());
    }
    auto called = [&](const std::string& fn) { return used.count(fn) > 0; };
    for (const std::string& fn : required) {
        EXPECT_TRUE(called(fn)) << fn << " is required but the library never calls it: make it "
                                << "TERRAIN_GL_FN_OPTIONAL";
    }
    for (const std::string& fn : optional) {
        if (fn == "glDebugMessageCallback" || fn == "glDebugMessageControl" ||
            fn == "glObjectLabel" || fn == "glGetObjectLabel") {
            continue; // KHR_debug: used when present
        }
        if (fn == "glGenQueries" || fn == "glDeleteQueries" || fn == "glBeginQuery" ||
            fn == "glEndQuery" || fn == "glGetQueryObjectiv" || fn == "glGetQueryObjectui64v") {
            continue; // timer queries: used when present (gl::TimerQuery::available)
        }
        EXPECT_FALSE(called(fn)) << fn << " is called by the library but optional: make it "
                                 << "TERRAIN_GL_FN (or check it is loaded before calling)";
    }
}

} // namespace
