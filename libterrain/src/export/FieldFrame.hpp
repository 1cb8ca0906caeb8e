#pragma once
// What tiled export knows of a field before reading its heights: its samples' grid in the world
// frame, its place on the globe and its height range. From a heightfield in memory, or from a
// HeightTileSource's info when the raster is bigger than memory.

#include <terrain/Georeference.hpp>

#include <glm/vec2.hpp>

#include <optional>

namespace terrain {
class Heightfield;
struct HeightTileSourceInfo;
} // namespace terrain

namespace terrain::detail {

class FieldFrame {
public:
    // Implicit: every scheme and plan function takes a heightfield in memory as before.
    FieldFrame(const Heightfield& field); // NOLINT(google-explicit-constructor)
    // A tile source's height range is what it knows without reading every sample (perhaps
    // nothing); the export widens it by the heights of the tiles it samples.
    explicit FieldFrame(const HeightTileSourceInfo& info);

    int width() const { return m_width; }
    int height() const { return m_height; }
    glm::vec2 spacing() const { return m_spacing; }
    glm::vec2 origin() const { return m_origin; }
    const std::optional<Georeference>& georeference() const { return m_georeference; }
    // Lowest and highest height known; highest below lowest when nothing is known.
    float minHeight() const { return m_minHeight; }
    float maxHeight() const { return m_maxHeight; }

private:
    int m_width = 0;
    int m_height = 0;
    glm::vec2 m_spacing{1.0f};
    glm::vec2 m_origin{0.0f};
    std::optional<Georeference> m_georeference;
    float m_minHeight = 0.0f;
    float m_maxHeight = 0.0f;
};

} // namespace terrain::detail
