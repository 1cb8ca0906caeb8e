#pragma once

namespace terrain {

// A size in pixels.
struct Extent {
    int width = 0;
    int height = 0;
    friend bool operator==(const Extent&, const Extent&) = default;
};

} // namespace terrain
