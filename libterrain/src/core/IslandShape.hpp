#pragma once

#include <terrain/IslandDesc.hpp>

#include <cstdint>
#include <span>

namespace terrain::detail {

// The procedural island's shape before normalisation, at any sample: generateIsland fills a whole
// field with it, and code that makes fields too big to hold (terrain-make-dem, tiles made on
// demand) fills strips or tiles of the same field, bit for bit the same values.
class IslandShape {
public:
    // Resolves the desc's defaults; throws Error for an invalid desc.
    explicit IslandShape(const IslandDesc& desc);

    int width() const { return m_width; }
    int height() const { return m_height; }
    // World units between samples, the same along x and z.
    float spacing() const { return m_spacing; }
    // The threads a fill uses: the desc's, or every core.
    int threads() const { return m_threads; }

    // The raw value (about 0..1, not normalised) at sample (column, row); any position, also
    // fractional or beyond the field.
    float at(float column, float row) const;
    // Rows [firstRow, firstRow + rowCount) into out (rowCount * width() floats), on threads()
    // threads.
    void fillRows(int firstRow, int rowCount, std::span<float> out) const;

private:
    int m_width = 0;
    int m_height = 0;
    float m_spacing = 0.0f;
    int m_threads = 1;
    std::uint32_t m_seed = 1;
    int m_octaves = 0;
    float m_invFeature = 0.0f;
    float m_ridgeWeight = 0.0f;
    float m_centreX = 0.0f;
    float m_centreZ = 0.0f;
    float m_invRadius = 0.0f;
};

} // namespace terrain::detail
