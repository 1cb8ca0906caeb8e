#include <terrain/Error.hpp>
#include <terrain/SceneDesc.hpp>

#include "core/AtomicFile.hpp"
#include "core/DescEnums.hpp"
#include "core/DescFields.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <type_traits>

namespace terrain {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string typeName(const json& j) {
    return j.is_null()      ? "null"
           : j.is_boolean() ? "a boolean"
           : j.is_number()  ? "a number"
           : j.is_string()  ? "a string"
           : j.is_array()   ? "an array"
                            : "an object";
}

[[noreturn]] void fail(const std::string& source, const std::string& path,
                       const std::string& what) {
    throw Error(ErrorCode::InvalidValue, source + ": " + path + ": " + what);
}

// Reads values from a JSON object into a desc; every key it does not know is an error.
class JsonReader {
public:
    JsonReader(const json& object, std::string source, std::string prefix, fs::path baseDir)
        : m_object(object)
        , m_source(std::move(source))
        , m_prefix(std::move(prefix))
        , m_baseDir(std::move(baseDir)) {
        if (!m_object.is_object()) {
            fail(m_source, m_prefix.empty() ? "(top level)" : m_prefix,
                 "must be an object, got " + typeName(m_object));
        }
    }

    template <class T>
    void field(const char* name, T& value, const char* /*doc*/) {
        m_known.insert(name);
        if (const auto it = m_object.find(name); it != m_object.end()) {
            read(*it, pathOf(name), value);
        }
    }
    template <class T>
    void object(const char* name, T& value, const char* /*doc*/) {
        m_known.insert(name);
        if (const auto it = m_object.find(name); it != m_object.end()) {
            JsonReader nested(*it, m_source, pathOf(name), m_baseDir);
            detail::describe(nested, value);
            nested.finish();
        }
    }
    template <class T>
    void objectArray(const char* name, std::vector<T>& values, const char* /*doc*/) {
        m_known.insert(name);
        const auto it = m_object.find(name);
        if (it == m_object.end()) {
            return;
        }
        if (!it->is_array()) {
            fail(m_source, pathOf(name), "must be an array, got " + typeName(*it));
        }
        values.clear();
        for (std::size_t i = 0; i < it->size(); ++i) {
            T value{};
            JsonReader nested((*it)[i], m_source, pathOf(name) + "[" + std::to_string(i) + "]",
                              m_baseDir);
            detail::describe(nested, value);
            nested.finish();
            values.push_back(value);
        }
    }
    void finish() const {
        for (const auto& [key, value] : m_object.items()) {
            if (m_known.count(key) == 0) {
                fail(m_source, pathOf(key), "unknown key (see docs/configuration.md)");
            }
        }
    }

private:
    std::string pathOf(const std::string& name) const {
        return m_prefix.empty() ? name : m_prefix + "." + name;
    }

    void read(const json& j, const std::string& path, float& out) const {
        if (!j.is_number()) {
            fail(m_source, path, "must be a number, got " + typeName(j));
        }
        const double v = j.get<double>();
        if (!std::isfinite(v) || std::abs(v) > double(std::numeric_limits<float>::max())) {
            fail(m_source, path, "must be a finite number");
        }
        out = float(v);
    }
    void read(const json& j, const std::string& path, int& out) const {
        if (!j.is_number_integer()) {
            fail(m_source, path,
                 "must be a whole number, got " + (j.is_number() ? j.dump() : typeName(j)));
        }
        const auto v = j.get<long long>();
        if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
            fail(m_source, path, j.dump() + " is out of the range of a whole number");
        }
        out = int(v);
    }
    void read(const json& j, const std::string& path, std::uint32_t& out) const {
        if (!j.is_number_unsigned() || j.get<unsigned long long>() > 0xffffffffULL) {
            fail(m_source, path, "must be a whole number in 0..4294967295, got " + j.dump());
        }
        out = std::uint32_t(j.get<unsigned long long>());
    }
    // std::size_t fields (byte limits) are std::uint64_t on the 64-bit targets libterrain builds
    // for.
    static_assert(std::is_same_v<std::size_t, std::uint64_t>);
    void read(const json& j, const std::string& path, std::uint64_t& out) const {
        if (!j.is_number_unsigned()) {
            fail(m_source, path, "must be a whole number >= 0, got " + j.dump());
        }
        out = j.get<std::uint64_t>();
    }
    template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
    void read(const json& j, const std::string& path, E& out) const {
        const std::string text = j.is_string() ? j.get<std::string>() : std::string();
        for (const auto& [value, name] : detail::EnumNames<E>::kNames) {
            if (text == name) {
                out = value;
                return;
            }
        }
        fail(m_source, path, "must be " + detail::enumChoices<E>() + ", got " + j.dump());
    }
    void read(const json& j, const std::string& path, std::optional<float>& out) const {
        if (j.is_null()) {
            out.reset();
            return;
        }
        float value = 0.0f;
        read(j, path, value);
        out = value;
    }
    // null follows the terrain again (with the default's island value: a desc is read into
    // defaults); anything else is given.
    template <class T>
    void read(const json& j, const std::string& path, Fitted<T>& out) const {
        if (j.is_null()) {
            out = Fitted<T>::follow(out.value());
            return;
        }
        T value = out.value();
        read(j, path, value);
        out = value;
    }
    void read(const json& j, const std::string& path, bool& out) const {
        if (!j.is_boolean()) {
            fail(m_source, path, "must be true or false, got " + typeName(j));
        }
        out = j.get<bool>();
    }
    void read(const json& j, const std::string& path, fs::path& out) const {
        if (!j.is_string()) {
            fail(m_source, path, "must be a file path (a string), got " + typeName(j));
        }
        const fs::path value = j.get<std::string>();
        out = value.empty() || value.is_absolute() || m_baseDir.empty() ? value : m_baseDir / value;
    }
    template <int N>
    void read(const json& j, const std::string& path, glm::vec<N, float>& out) const {
        if (!j.is_array() || j.size() != std::size_t(N)) {
            fail(m_source, path,
                 "must be an array of " + std::to_string(N) + " numbers, got " + j.dump());
        }
        for (int i = 0; i < N; ++i) {
            read(j[std::size_t(i)], path + "[" + std::to_string(i) + "]", out[i]);
        }
    }
    template <std::size_t N>
    void read(const json& j, const std::string& path, std::array<fs::path, N>& out) const {
        if (!j.is_array() || j.size() != N) {
            fail(m_source, path, "must be an array of " + std::to_string(N) + " file paths");
        }
        for (std::size_t i = 0; i < N; ++i) {
            read(j[i], path + "[" + std::to_string(i) + "]", out[i]);
        }
    }

    const json& m_object;
    std::string m_source;
    std::string m_prefix;
    fs::path m_baseDir;
    std::set<std::string> m_known;
};

// Writes every field of a desc into a JSON object.
class JsonWriter {
public:
    // With fileNamesOnly, paths keep their file name alone (for files handed to others). With
    // `paths`, each path goes there instead, its place in the JSON holding its index: a form of
    // the desc that any path can take, UTF-8 or not (for comparing and for set()).
    explicit JsonWriter(json& object, bool fileNamesOnly = false,
                        std::vector<fs::path>* paths = nullptr)
        : m_object(object)
        , m_fileNamesOnly(fileNamesOnly)
        , m_paths(paths) {
        m_object = json::object();
    }

    template <class T>
    void field(const char* name, const T& value, const char* /*doc*/) {
        m_object[name] = toJson(value);
    }
    void field(const char* name, const fs::path& value, const char* /*doc*/) {
        m_object[name] = pathJson(value);
    }
    template <std::size_t N>
    void field(const char* name, const std::array<fs::path, N>& value, const char* /*doc*/) {
        json array = json::array();
        for (const fs::path& p : value) {
            array.push_back(pathJson(p));
        }
        m_object[name] = array;
    }
    template <class T>
    void object(const char* name, T& value, const char* /*doc*/) {
        json nested;
        JsonWriter writer(nested, m_fileNamesOnly, m_paths);
        detail::describe(writer, value);
        m_object[name] = nested;
    }
    template <class T>
    void objectArray(const char* name, std::vector<T>& values, const char* /*doc*/) {
        json array = json::array();
        for (T& value : values) {
            json nested;
            JsonWriter writer(nested, m_fileNamesOnly, m_paths);
            detail::describe(writer, value);
            array.push_back(nested);
        }
        m_object[name] = array;
    }

    // The shortest decimal that reads back as the same float, so 0.1f is written 0.1.
    static json toJson(float v) {
        char text[32];
        const auto result = std::to_chars(text, text + sizeof text, v);
        return std::strtod(std::string(text, result.ptr).c_str(), nullptr);
    }
    static json toJson(int v) { return v; }
    static json toJson(std::uint32_t v) { return v; }
    static json toJson(std::uint64_t v) { return v; }
    template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
    static json toJson(E v) {
        return detail::enumName(v);
    }
    static json toJson(const std::optional<float>& v) { return v ? toJson(*v) : json(nullptr); }
    static json toJson(bool v) { return v; }
    template <class T>
    static json toJson(const Fitted<T>& v) {
        return v.given() ? toJson(v.value()) : json(nullptr);
    }
    static json toJson(const fs::path& v) { return v.string(); }
    template <int N>
    static json toJson(const glm::vec<N, float>& v) {
        json a = json::array();
        for (int i = 0; i < N; ++i) {
            a.push_back(v[i]);
        }
        return a;
    }
    template <std::size_t N>
    static json toJson(const std::array<fs::path, N>& v) {
        json a = json::array();
        for (const fs::path& p : v) {
            a.push_back(p.string());
        }
        return a;
    }

private:
    json pathJson(const fs::path& value) const {
        if (m_paths != nullptr) {
            m_paths->push_back(value);
            return m_paths->size() - 1;
        }
        return toJson(m_fileNamesOnly ? value.filename() : value);
    }
    json& m_object;
    bool m_fileNamesOnly;
    std::vector<fs::path>* m_paths;
};

// Lists every key with its type, default and meaning, for docs/configuration.md.
class ReferenceWriter {
public:
    explicit ReferenceWriter(std::ostringstream& out, std::string prefix = {})
        : m_out(out)
        , m_prefix(std::move(prefix)) {}

    template <class T>
    void field(const char* name, const T& value, const char* doc) {
        m_out << "| `" << pathOf(name) << "` | " << typeOf(value) << " | `"
              << JsonWriter::toJson(value).dump() << "` | " << doc << " |\n";
    }
    template <class T>
    void field(const char* name, const Fitted<T>& value, const char* doc) {
        m_out << "| `" << pathOf(name) << "` | " << typeOf(value.value())
              << " or null | `null`: fitted (island `" << JsonWriter::toJson(value.value()).dump()
              << "`) | " << doc << " |\n";
    }
    template <class T>
    void object(const char* name, T& value, const char* doc) {
        m_out << "| `" << pathOf(name) << "` | object | | " << doc << " |\n";
        ReferenceWriter nested(m_out, pathOf(name));
        detail::describe(nested, value);
    }
    template <class T>
    void objectArray(const char* name, std::vector<T>& values, const char* doc) {
        json array = json::array();
        for (T& value : values) {
            json nested;
            JsonWriter writer(nested);
            detail::describe(writer, value);
            array.push_back(nested);
        }
        m_out << "| `" << pathOf(name) << "` | array of objects | `" << array.dump() << "` | "
              << doc << " |\n";
        T element{};
        ReferenceWriter nested(m_out, pathOf(name) + "[]");
        detail::describe(nested, element);
    }

private:
    std::string pathOf(const std::string& name) const {
        return m_prefix.empty() ? name : m_prefix + "." + name;
    }
    static const char* typeOf(float) { return "number"; }
    static const char* typeOf(int) { return "integer"; }
    static const char* typeOf(std::uint32_t) { return "integer >= 0"; }
    static const char* typeOf(std::uint64_t) { return "integer >= 0"; }
    template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
    static std::string typeOf(E) {
        return "string: " + detail::enumChoices<E>();
    }
    static const char* typeOf(const std::optional<float>&) { return "number or null"; }
    static const char* typeOf(bool) { return "boolean"; }
    static const char* typeOf(const fs::path&) { return "path"; }
    template <int N>
    static std::string typeOf(const glm::vec<N, float>&) {
        return "array of " + std::to_string(N) + " numbers";
    }
    template <std::size_t N>
    static std::string typeOf(const std::array<fs::path, N>&) {
        return "array of " + std::to_string(N) + " paths";
    }

    std::ostringstream& m_out;
    std::string m_prefix;
};

json parse(std::string_view text, const std::string& source) {
    try {
        return json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        // nlohmann's message ends in the byte offset; that names the place well enough.
        throw Error(ErrorCode::BadData, source + ": invalid JSON: " + e.what());
    } catch (const json::out_of_range& e) {
        // A number beyond a double (1e999) is out_of_range, not a parse_error.
        throw Error(ErrorCode::BadData, source + ": invalid JSON: " + e.what());
    }
}

// JSON text is UTF-8 but a path on Linux is any bytes: nlohmann throws its own type_error when
// it meets a string that is not UTF-8. This names the first such string by its key path ("" for
// j itself), or gives nullopt when every string is UTF-8.
std::optional<std::string> firstNonUtf8(const json& j, const std::string& path) {
    if (j.is_string()) {
        try {
            (void)j.dump();
        } catch (const json::type_error&) {
            return path;
        }
    } else if (j.is_object()) {
        for (const auto& [key, value] : j.items()) {
            if (auto found = firstNonUtf8(value, path.empty() ? key : path + "." + key)) {
                return found;
            }
        }
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i) {
            if (auto found = firstNonUtf8(j[i], path + "[" + std::to_string(i) + "]")) {
                return found;
            }
        }
    }
    return std::nullopt;
}

// Reads `j` over `start`: keys it lacks keep start's values.
SceneDesc read(const json& j, const std::string& source, const fs::path& baseDir,
               SceneDesc desc = {}) {
    JsonReader reader(j, source, "", baseDir);
    detail::describe(reader, desc);
    reader.finish();
    try {
        desc.validate();
    } catch (const Error& e) {
        throw Error(source + ": " + e.what(), e.code());
    }
    return desc;
}

} // namespace

SceneDesc SceneDesc::fromJson(std::string_view json, const std::string& sourceName,
                              const fs::path& baseDir) {
    return read(parse(json, sourceName), sourceName, baseDir);
}

SceneDesc SceneDesc::load(const fs::path& path) {
    const std::string name = path.string();
    std::error_code ec;
    if (!fs::exists(path, ec)) {
        throw Error(ErrorCode::Io, "config '" + name + "': file does not exist");
    }
    if (fs::is_directory(path, ec)) {
        throw Error(ErrorCode::Io, "config '" + name + "': is a directory, not a JSON file");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw Error(ErrorCode::Io, "config '" + name + "': cannot be read");
    }
    std::ostringstream text;
    text << in.rdbuf();
    return fromJson(text.str(), "config '" + name + "'", fs::absolute(path).parent_path());
}

std::string SceneDesc::toJson(PathForm paths) const {
    json j;
    JsonWriter writer(j, paths == PathForm::FileNameOnly);
    detail::describe(writer, const_cast<SceneDesc&>(*this)); // the writer only reads
    if (const auto key = firstNonUtf8(j, "")) {
        throw Error(ErrorCode::InvalidValue,
                    "SceneDesc: " + *key +
                        ": the path is not UTF-8 text, which a JSON configuration cannot hold");
    }
    return j.dump(2) + "\n";
}

void SceneDesc::save(const fs::path& path) const {
    const std::string text = toJson();
    AtomicFile file(path);
    {
        std::ofstream out(file.temporaryPath(), std::ios::binary);
        out << text;
        out.flush();
        if (!out) {
            throw Error(ErrorCode::Io,
                        "config '" + path.string() + "': writing failed (disk full?)");
        }
    }
    file.commit();
}

void SceneDesc::set(std::string_view keyPath, std::string_view value) {
    if (keyPath.empty()) {
        throw Error(ErrorCode::InvalidValue, "--set: empty key (write key.path=value)");
    }
    json parsed;
    try {
        parsed = json::parse(value.begin(), value.end());
    } catch (const json::parse_error&) {
        parsed = std::string(value); // a bare word is a string (a file path, say)
    } catch (const json::out_of_range&) {
        parsed = std::string(value); // 1e999: too big for a number, so the key's check refuses it
    }
    if (firstNonUtf8(parsed, "")) {
        throw Error(ErrorCode::InvalidValue,
                    "--set " + std::string(keyPath) + ": the value is not UTF-8 text");
    }
    // The keys as they are, paths set aside (any path, UTF-8 or not, may stand elsewhere in the
    // desc): only the overridden key is read back, over *this.
    std::vector<fs::path> paths;
    json whole;
    JsonWriter writer(whole, false, &paths);
    detail::describe(writer, *this);
    json sparse = json::object();
    json* override = &sparse;
    json* node = &whole;
    std::string walked;
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = keyPath.find('.', start);
        const std::string key(keyPath.substr(
            start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
        walked += (walked.empty() ? "" : ".") + key;
        if (!node->is_object() || !node->contains(key)) {
            throw Error(ErrorCode::InvalidValue, "--set " + std::string(keyPath) +
                                                     ": unknown key '" + walked +
                                                     "' (see docs/configuration.md)");
        }
        node = &(*node)[key];
        override = &(*override)[key];
        if (dot == std::string_view::npos) {
            break;
        }
        start = dot + 1;
    }
    *override = parsed;
    *this = read(sparse, "--set " + std::string(keyPath), {}, *this);
}

bool operator==(const SceneDesc& a, const SceneDesc& b) {
    // Field by field in the JSON form, paths compared as paths (not as text, which a path that
    // is not UTF-8 cannot be).
    auto flatten = [](const SceneDesc& desc, std::vector<fs::path>& paths) {
        json j;
        JsonWriter writer(j, false, &paths);
        detail::describe(writer, const_cast<SceneDesc&>(desc)); // the writer only reads
        return j;
    };
    std::vector<fs::path> pathsA;
    std::vector<fs::path> pathsB;
    return flatten(a, pathsA) == flatten(b, pathsB) && pathsA == pathsB;
}

std::string SceneDesc::configurationReference() {
    std::ostringstream out;
    out << "| key | type | default | meaning |\n| --- | --- | --- | --- |\n";
    SceneDesc defaults;
    ReferenceWriter writer(out);
    detail::describe(writer, defaults);
    return out.str();
}

} // namespace terrain
