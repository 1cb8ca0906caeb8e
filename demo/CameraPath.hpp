#pragma once

#include <terrain/Camera.hpp>

#include <filesystem>
#include <vector>

namespace demo {

// A recorded flight: poses at times, played back by linear interpolation. The file has one
// "t x y z yaw pitch" line per key (seconds, world units, degrees); '#' starts a comment.
class CameraPath {
public:
    struct Key {
        double time;
        float x, y, z, yaw, pitch;
    };

    // Throws terrain::Error naming the file and line on bad input (fewer than 1 key, times not
    // increasing, a non-number).
    static CameraPath load(const std::filesystem::path& path);
    // Sets the camera to the pose at time t (clamped to the first and last key).
    void apply(double t, terrain::Camera& camera) const;
    double duration() const;

    void add(const Key& key);
    // Writes the keys atomically; throws terrain::Error naming the path.
    void save(const std::filesystem::path& path) const;
    const std::vector<Key>& keys() const { return m_keys; }

private:
    std::vector<Key> m_keys;
};

} // namespace demo
