#include <terrain/GerstnerGrid.hpp>

#include <terrain/Error.hpp>

#include <cmath>
#include <string>

namespace terrain {
namespace {

// Keeps (gridSize + 1)^2 and every index far from overflow; 65536^2 vertices is 16 GiB per array.
constexpr int kMaxGridSize = 65536;

} // namespace

std::size_t GerstnerGrid::vertexCount() const {
    const auto side = static_cast<std::size_t>(verticesPerSide());
    return side * side;
}

void GerstnerGrid::validate() const {
    if (gridSize < 1 || gridSize > kMaxGridSize) {
        throw Error(ErrorCode::InvalidValue, "GerstnerGrid.gridSize = " + std::to_string(gridSize) +
                                                 ": must be in [1, " +
                                                 std::to_string(kMaxGridSize) + "] quads per side");
    }
    if (!std::isfinite(extent) || extent <= 0.0f) {
        throw Error(ErrorCode::InvalidValue, "GerstnerGrid.extent = " + std::to_string(extent) +
                                                 ": must be > 0 world units");
    }
    if (!std::isfinite(centre.x) || !std::isfinite(centre.y)) {
        throw Error(ErrorCode::InvalidValue, "GerstnerGrid.centre is not finite");
    }
    if (!std::isfinite(level)) {
        throw Error(ErrorCode::InvalidValue, "GerstnerGrid.level is not finite");
    }
}

} // namespace terrain
