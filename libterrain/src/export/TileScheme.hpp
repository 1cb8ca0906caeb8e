#pragma once
// Where the tiles of a pyramid lie and how their points map onto the heightfield. A scheme has
// its own 2D coordinates (x growing east, y growing north): metres of the local east-north-up
// frame for 3D Tiles, longitude and latitude in degrees for quantized-mesh's geodetic scheme.
// Tile (level, x, y) is column x (from the west) and row y (from the south) of the 2^level x
// 2^level (times rootColumns along x) grid over the scheme's root rectangle.

#include "export/FieldFrame.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <compare>
#include <memory>
#include <span>
#include <string>

namespace terrain {
struct Georeference;
} // namespace terrain

namespace terrain::detail {

struct TileId {
    int level = 0;
    int x = 0;
    int y = 0;
    friend auto operator<=>(const TileId&, const TileId&) = default;
};

// An axis-aligned rectangle in scheme coordinates.
struct SchemeRect {
    double west = 0.0;
    double south = 0.0;
    double east = 0.0;
    double north = 0.0;
    double width() const { return east - west; }
    double height() const { return north - south; }
};

// A rectangle of samples, inclusive: rows i0..i1, columns j0..j1 (at least 2 x 2 samples).
struct SampleRegion {
    int i0 = 0;
    int j0 = 0;
    int i1 = 0;
    int j1 = 0;
    static SampleRegion whole(const FieldFrame& field);
};

class TileScheme {
public:
    virtual ~TileScheme() = default;

    // 3D Tiles over `field`: the local east-north-up frame at the world origin (on the WGS84
    // globe for a georeferenced field, whose curvature the heights then include; a flat local
    // frame for a plain image). The root rectangle is the field's extent in that frame.
    // `region` (default: the whole field) is the part of the field the tiles cover; the frame is
    // the field's either way, so a region's tiles line up with the whole field's.
    static std::unique_ptr<TileScheme> localFrame(const FieldFrame& field,
                                                  const SampleRegion& region);
    // quantized-mesh's geodetic TMS scheme (EPSG:4326, two root tiles) over a georeferenced
    // field; throws Error naming `name` when the field has no CRS.
    static std::unique_ptr<TileScheme> geodetic(const FieldFrame& field, const SampleRegion& region,
                                                const std::string& name);

    // The samples the tiles cover.
    const SampleRegion& region() const { return m_region; }
    // Tiles along x at level 0 (rows: always one).
    int rootColumns() const { return m_rootColumns; }
    const SchemeRect& rootRect() const { return m_root; }
    // The part of the scheme the field's samples cover (its bounding rectangle).
    const SchemeRect& dataRect() const { return m_data; }
    // The rectangle of a tile. Neighbours' shared sides are the same doubles bit for bit.
    SchemeRect tileRect(const TileId& id) const;
    // The tiles of `level` whose rectangle meets dataRect(): [x0, x1] x [y0, y1], inclusive.
    struct TileRange {
        int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    };
    TileRange tilesOverData(int level) const;

    // World (x, z) of the field for scheme points; (NaN, NaN) where the point has no place on
    // the field's map. Thread-safe (each thread keeps its own transformations).
    virtual void toWorld(std::span<const glm::dvec2> scheme, std::span<glm::dvec2> world) const = 0;
    // The exported position of the terrain point at scheme point `p` and world height `h`:
    // (east, north, up) metres in the local frame, or (longitude, latitude, height).
    virtual glm::dvec3 outputPosition(const glm::dvec2& p, double h) const = 0;
    // Longitude and latitude (degrees) of the local frame's origin, for the tileset's transform;
    // false for a plain image's local frame, which is not on the globe.
    virtual bool originOnGlobe(glm::dvec2& longitudeLatitude) const = 0;
    // Metres per scheme unit near the data, along y: what the finest level is chosen from.
    virtual double metresPerUnit() const = 0;

protected:
    SampleRegion m_region;
    int m_rootColumns = 1;
    SchemeRect m_root;
    SchemeRect m_data;
};

} // namespace terrain::detail
