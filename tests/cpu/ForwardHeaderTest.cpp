// terrain/Forward.hpp declares every public type, so a header can name any of them without
// including its definition; this file includes Forward.hpp and no other libterrain header.
#include <terrain/Forward.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

// Compiles only if the declarations are usable as declarations.
[[maybe_unused]] void namesWithoutDefinitions(terrain::Scene*, const terrain::SceneDesc&,
                                              terrain::Fitted<float>*, terrain::Key) {}

std::string readAll(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(ForwardHeader, DeclaresEveryPublicType) {
    const fs::path headers = fs::path(TERRAIN_SOURCE_DIR) / "libterrain" / "include" / "terrain";
    const std::string forward = readAll(headers / "Forward.hpp");
    const std::regex definition(R"(^(class|struct|enum class) (\w+)( final)?( : [^{]*)? ?\{)",
                                std::regex::multiline);
    std::set<std::string> missing;
    int types = 0;
    for (const auto& file : fs::directory_iterator(headers)) {
        const std::string text = readAll(file.path());
        for (auto it = std::sregex_iterator(text.begin(), text.end(), definition);
             it != std::sregex_iterator(); ++it) {
            ++types;
            const std::string kind = (*it)[1].str();
            const std::string name = (*it)[2].str();
            const std::string declared = kind + " " + name + ";";
            if (forward.find(declared) == std::string::npos) {
                missing.insert(file.path().filename().string() + ": " + declared);
            }
        }
    }
    EXPECT_GT(types, 60);
    // Fitted is a template: declared with its parameter list.
    missing.erase("Fitted.hpp: class Fitted;");
    EXPECT_NE(forward.find("template <typename T>\nclass Fitted;"), std::string::npos);
    for (const std::string& m : missing) {
        ADD_FAILURE() << "Forward.hpp lacks " << m;
    }
}

} // namespace
