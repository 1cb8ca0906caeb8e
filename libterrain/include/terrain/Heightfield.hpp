#pragma once

#include <terrain/Georeference.hpp>
#include <terrain/HeightfieldDesc.hpp>
#include <terrain/PixelType.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace terrain {

class HeightfieldSource;
struct HeightfieldSourceInfo;
class Image;

// A regular grid of world heights, row-major, row i = image row i (the top, northern row of the
// file is row 0), column j = image column j.
//
// World mapping: sample (i, j) -> position (origin.x + j * spacing.x, height(i, j),
// origin.y + i * spacing.y), uv(i, j) = (j / (width - 1), i / (height - 1)).
// - Plain images keep the reference's mapping: origin (0, 0) and spacing horizontalScale, so the
//   field spans x in [0, (width-1)*s] and z in [0, (height-1)*s].
// - Georeferenced sources are in metres, +x east, +z south, with the origin at the centre of the
//   extent (origin = -extent / 2), so positions stay small and precise even for a 30 km DEM;
//   georeference() says where that is on the Earth.
// A renderer that uploads heights() as an R32F texture row 0 first samples it with exactly these
// uvs (no flip).
//
// Holes: NaN samples and the source's nodata value. heights() holds a finite value everywhere,
// holes filled from their nearest valid neighbours so normals, LOD bounds and filtering never see
// a NaN, and holeMask() marks them; a cell (the quad between four samples) with a hole at any
// corner is not part of the surface. minHeight and maxHeight count valid samples only.
//
// Image sources use their first channel only: a paletted grey BMP comes from OpenImageIO as RGB
// with R = G = B, and for RGB(A) height maps the first channel is the height by convention.
class Heightfield {
public:
    // An empty field (width() == 0); every other constructor yields at least 2x2 samples.
    Heightfield() = default;

    // Reads any raster HeightfieldSource::open reads: georeferenced files through GDAL (GeoTIFF,
    // COG, .hgt, .asc, VRT, ...), plain images through OpenImageIO (8-bit BMP/PNG, 16-bit
    // PNG/TIFF, float TIFF/EXR). Throws Error naming the path and the problem (unreadable, too
    // small, too large, infinite sample, no valid sample, a rotated geotransform, ...).
    static Heightfield load(const std::filesystem::path& path, const HeightfieldDesc& desc = {});

    // Every sample of `source`, mapped by `desc`.
    static Heightfield fromSource(HeightfieldSource& source, const HeightfieldDesc& desc = {});

    // From an image in memory; sourceName is used in error messages.
    static Heightfield fromImage(const Image& image, const HeightfieldDesc& desc = {},
                                 std::string_view sourceName = "image");

    // From width * height float samples in row-major order (row i at samples[i * width]); NaN
    // samples are holes. The defaults are those of a float source (verticalScale 1, offset 0).
    static Heightfield fromSamples(int width, int height, std::span<const float> samples,
                                   const HeightfieldDesc& desc = {},
                                   std::string_view sourceName = "memory");
    // The same, taking ownership of the samples: no copy, which matters at 8k x 8k and above.
    static Heightfield fromSamples(int width, int height, std::vector<float>&& samples,
                                   const HeightfieldDesc& desc = {},
                                   std::string_view sourceName = "memory");

    // World heights already mapped, placed explicitly: sample (i, j) at world (origin.x + j *
    // spacing.x, origin.y + i * spacing.y), NaN samples holes. For fields derived from another
    // one's world frame (a streamed terrain's coarse copy); `georeference` is carried along.
    static Heightfield fromWorldGrid(int width, int height, std::vector<float>&& heights,
                                     glm::vec2 spacing, glm::vec2 origin,
                                     std::optional<Georeference> georeference,
                                     std::string_view sourceName);

    // Samples per row, i.e. number of columns j (>= 2; 0 when empty).
    int width() const { return m_width; }
    // Number of rows i (>= 2; 0 when empty).
    int height() const { return m_height; }
    bool empty() const { return m_width == 0; }
    // World units between neighbouring samples along x (columns) and z (rows).
    glm::vec2 spacing() const { return m_spacing; }
    // World (x, z) of sample (0, 0).
    glm::vec2 origin() const { return m_origin; }
    // The vertical scale and offset that were applied (after defaults and normalisation), and
    // the exaggeration applied after them.
    float verticalScale() const { return m_verticalScale; }
    float offset() const { return m_offset; }
    float verticalExaggeration() const { return m_exaggeration; }
    // Pixel type of the source (F32 for memory and georeferenced sources).
    PixelType sourceType() const { return m_sourceType; }
    // Set when the source was georeferenced: the CRS and where the world origin is in it.
    const std::optional<Georeference>& georeference() const { return m_georeference; }

    // World height of row i, column j (a hole's filled value; bounds unchecked).
    float sample(int i, int j) const { return m_heights[std::size_t(i) * m_width + j]; }
    // All world heights, row-major, width() * height() finite values.
    std::span<const float> heights() const { return m_heights; }
    // Lowest and highest world height of the valid samples.
    float minHeight() const { return m_minHeight; }
    float maxHeight() const { return m_maxHeight; }

    // Number of hole samples (0 for most fields).
    std::size_t holeCount() const { return m_holeCount; }
    // One byte per sample, row-major, 1 at a hole; empty when there are none.
    std::span<const std::uint8_t> holeMask() const { return m_holes; }
    bool isHole(int i, int j) const {
        return !m_holes.empty() && m_holes[std::size_t(i) * m_width + j] != 0;
    }
    // True when the cell whose top-left sample is (i, j) has a hole at any of its four corners
    // (i, j < width - 1, height - 1): such a cell is not part of the surface.
    bool cellIsHole(int i, int j) const {
        return isHole(i, j) || isHole(i, j + 1) || isHole(i + 1, j) || isHole(i + 1, j + 1);
    }

    // World extent along x: (width - 1) * spacing.x.
    float worldWidth() const { return float(m_width - 1) * m_spacing.x; }
    // World extent along z: (height - 1) * spacing.y.
    float worldDepth() const { return float(m_height - 1) * m_spacing.y; }
    // Corners of the world bounding box of the samples.
    glm::vec3 worldMin() const { return {m_origin.x, m_minHeight, m_origin.y}; }
    glm::vec3 worldMax() const {
        return {m_origin.x + worldWidth(), m_maxHeight, m_origin.y + worldDepth()};
    }

    // World position of sample (i, j) by the mapping above.
    glm::vec3 position(int i, int j) const {
        return {m_origin.x + float(j) * m_spacing.x, sample(i, j),
                m_origin.y + float(i) * m_spacing.y};
    }
    // Texture coordinate of sample (i, j) by the mapping above.
    glm::vec2 uv(int i, int j) const {
        return {float(j) / float(m_width - 1), float(i) / float(m_height - 1)};
    }
    // Continuous sample coordinates (column, row) of world (x, z).
    glm::vec2 sampleAt(float x, float z) const {
        return {(x - m_origin.x) / m_spacing.x, (z - m_origin.y) / m_spacing.y};
    }
    // Smooth unit normal at sample (i, j): central differences of the heights, one-sided at the
    // border. TerrainMesh uses the same formula.
    glm::vec3 normal(int i, int j) const;

    // Bilinear world height at world (x, z). Outside the field the query is clamped to the
    // nearest border point, so a camera flying past the edge sees the edge height; over a hole it
    // is the filled height. Never throws.
    float heightAt(float x, float z) const;
    // Bilinear world height at continuous sample coordinates (column u, row v), clamped like
    // heightAt: what a shader's GL_LINEAR fetch of the height texture returns at uv
    // ((u + 0.5) / width, (v + 0.5) / height). Integer (u, v) give sample(v, u) exactly.
    float heightAtSample(float u, float v) const;
    // Unit normal at world (x, z): the bilinear blend of the four surrounding sample normals,
    // renormalised (matches the smooth shading of the mesh); clamped at the border like heightAt.
    glm::vec3 normalAt(float x, float z) const;

private:
    // Maps raw samples (as `info` describes them) by `desc`, places them and fills the holes;
    // rawMin..rawMax is the range of the finite raw samples, holes the count of NaN ones.
    static Heightfield build(std::vector<float> raw, const HeightfieldSourceInfo& info,
                             const HeightfieldDesc& desc, float rawMin, float rawMax,
                             std::size_t holes);

    int m_width = 0;
    int m_height = 0;
    glm::vec2 m_spacing{HeightfieldDesc::kDefaultHorizontalScale};
    glm::vec2 m_origin{0.0f};
    float m_verticalScale = 1.0f;
    float m_offset = 0.0f;
    float m_exaggeration = 1.0f;
    PixelType m_sourceType = PixelType::F32;
    std::optional<Georeference> m_georeference;
    std::size_t m_holeCount = 0;
    std::vector<std::uint8_t> m_holes;
    float m_minHeight = 0.0f;
    float m_maxHeight = 0.0f;
    std::vector<float> m_heights;
};

} // namespace terrain
