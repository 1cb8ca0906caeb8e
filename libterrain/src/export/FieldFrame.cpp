#include "export/FieldFrame.hpp"

#include <terrain/HeightTileSourceInfo.hpp>
#include <terrain/Heightfield.hpp>

#include <limits>

namespace terrain::detail {

FieldFrame::FieldFrame(const Heightfield& field)
    : m_width(field.width())
    , m_height(field.height())
    , m_spacing(field.spacing())
    , m_origin(field.origin())
    , m_georeference(field.georeference())
    , m_minHeight(field.minHeight())
    , m_maxHeight(field.maxHeight()) {}

FieldFrame::FieldFrame(const HeightTileSourceInfo& info)
    : m_width(info.width)
    , m_height(info.height)
    , m_spacing(info.spacing)
    , m_origin(info.origin)
    , m_georeference(info.georeference)
    , m_minHeight(info.heightRangeKnown ? info.minHeight : std::numeric_limits<float>::max())
    , m_maxHeight(info.heightRangeKnown ? info.maxHeight : std::numeric_limits<float>::lowest()) {}

} // namespace terrain::detail
