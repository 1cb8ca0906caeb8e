#include "CameraPath.hpp"

#include <terrain/Error.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace demo {

CameraPath CameraPath::load(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        throw terrain::Error("--path '" + name + "': not a readable file");
    }
    std::ifstream in(path);
    CameraPath result;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (const auto hash = line.find('#'); hash != std::string::npos) {
            line.resize(hash);
        }
        if (line.find_first_not_of(" \t\r") == std::string::npos) {
            continue;
        }
        std::istringstream fields(line);
        Key key{};
        std::string extra;
        if (!(fields >> key.time >> key.x >> key.y >> key.z >> key.yaw >> key.pitch) ||
            (fields >> extra) || !std::isfinite(key.time) || !std::isfinite(key.x) ||
            !std::isfinite(key.y) || !std::isfinite(key.z) || !std::isfinite(key.yaw) ||
            !std::isfinite(key.pitch)) {
            throw terrain::Error("--path '" + name + "' line " + std::to_string(number) +
                                 ": expected six numbers \"t x y z yaw pitch\"");
        }
        if (!result.m_keys.empty() && key.time <= result.m_keys.back().time) {
            throw terrain::Error("--path '" + name + "' line " + std::to_string(number) +
                                 ": times must increase");
        }
        result.m_keys.push_back(key);
    }
    if (result.m_keys.empty()) {
        throw terrain::Error("--path '" + name + "': no camera keys in the file");
    }
    return result;
}

void CameraPath::apply(double t, terrain::Camera& camera) const {
    if (m_keys.empty()) {
        return;
    }
    std::size_t i = 0;
    while (i + 1 < m_keys.size() && m_keys[i + 1].time <= t) {
        ++i;
    }
    const Key& a = m_keys[i];
    const Key& b = m_keys[std::min(i + 1, m_keys.size() - 1)];
    const double span = b.time - a.time;
    const float f = span > 0.0 ? float(std::clamp((t - a.time) / span, 0.0, 1.0)) : 0.0f;
    auto lerp = [f](float p, float q) { return p + (q - p) * f; };
    camera.setPose({lerp(a.x, b.x), lerp(a.y, b.y), lerp(a.z, b.z)}, lerp(a.yaw, b.yaw),
                   lerp(a.pitch, b.pitch));
}

double CameraPath::duration() const {
    return m_keys.empty() ? 0.0 : m_keys.back().time - m_keys.front().time;
}

void CameraPath::add(const Key& key) {
    m_keys.push_back(key);
}

void CameraPath::save(const std::filesystem::path& path) const {
    const std::filesystem::path temporary = path.string() + ".tmp";
    {
        std::ofstream out(temporary);
        out << "# t x y z yaw pitch (terrain-demo camera path)\n";
        for (const Key& k : m_keys) {
            out << k.time << ' ' << k.x << ' ' << k.y << ' ' << k.z << ' ' << k.yaw << ' '
                << k.pitch << '\n';
        }
        if (!out) {
            std::filesystem::remove(temporary);
            throw terrain::Error("--record '" + path.string() + "': writing failed");
        }
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        std::filesystem::remove(temporary);
        throw terrain::Error("--record '" + path.string() + "': " + ec.message());
    }
}

} // namespace demo
