#include <terrain/PostDesc.hpp>

#include "core/DescCheck.hpp"
#include "core/DescEnums.hpp"

namespace terrain {

void PostDesc::validate() const {
    using namespace detail;
    if (!(exposure > 0.0f && exposure <= 1e4f)) {
        failField("post.exposure", "in (0, 10000]", exposure);
    }
    checkEnum("post.toneMapping", toneMapping);
}

} // namespace terrain
