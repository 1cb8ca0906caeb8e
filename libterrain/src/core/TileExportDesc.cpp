#include <terrain/Error.hpp>
#include <terrain/TileExportDesc.hpp>

#include "core/DescCheck.hpp"

#include <string>

namespace terrain {

void TileExportDesc::validate() const {
    using namespace detail;
    scene.validate();
    if (maxLevel != -1) {
        checkRange("tiles.maxLevel", maxLevel, 0, kMaxLevel);
    }
    checkNonNegative("tiles.maxError", maxError);
    if (shardCount < 1) {
        failField("tiles.shard", "I/N with N >= 1",
                  std::to_string(shardIndex) + "/" + std::to_string(shardCount));
    }
    if (shardIndex < 0 || shardIndex >= shardCount) {
        failField("tiles.shard", "I/N with 0 <= I < N",
                  std::to_string(shardIndex) + "/" + std::to_string(shardCount));
    }
    checkRange("tiles.threads", threads, 0, 1024);
    if (firstRow < 0 || firstColumn < 0) {
        failField("tiles.region", "a first row and column >= 0",
                  std::to_string(firstRow) + ", " + std::to_string(firstColumn));
    }
    if (rows < 0 || rows == 1 || columns < 0 || columns == 1) {
        failField("tiles.region", "0 (to the end) or >= 2 rows and columns",
                  std::to_string(rows) + " x " + std::to_string(columns));
    }
}

} // namespace terrain
