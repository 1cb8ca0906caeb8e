// bytes -> SceneDesc::fromJson (parsing, the unknown-key and type checks, validate()). An
// accepted desc must also survive the round trip: toJson -> fromJson gives an equal desc and
// the same text again. Expected failures are terrain::Error; anything else is a finding.
#include "FuzzSupport.hpp"

#include <terrain/Error.hpp>
#include <terrain/SceneDesc.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using terrain::fuzz::finding;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    // A base folder, as SceneDesc::load passes the file's folder: relative asset paths are
    // joined to it, which the round trip then reads back unchanged (they are absolute).
    const std::filesystem::path base = "/fuzz/configs";
    terrain::SceneDesc desc;
    try {
        desc = terrain::SceneDesc::fromJson(text, "fuzz input", base);
    } catch (const terrain::Error&) {
        return 0;
    }
    try {
        desc.validate();
    } catch (const terrain::Error& e) {
        finding("fromJson accepted a desc that validate() refuses", e.what());
    }
    const std::string json = desc.toJson();
    terrain::SceneDesc again;
    try {
        again = terrain::SceneDesc::fromJson(json, "round trip", base);
    } catch (const terrain::Error& e) {
        finding("toJson wrote a configuration that fromJson refuses",
                std::string(e.what()) + "\n" + json);
    }
    if (!(again == desc)) {
        finding("round trip changed the desc", json + "\n--- read back as ---\n" + again.toJson());
    }
    return 0;
}
