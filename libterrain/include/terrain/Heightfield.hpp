#pragma once

#include <terrain/HeightfieldDesc.hpp>
#include <terrain/PixelType.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

namespace terrain {

class Image;

// A regular grid of world heights, row-major, row i = image row i (the top row of the file is
// row 0), column j = image column j.
//
// World mapping (the reference's, kept exactly):
//   sample (i, j) -> position (j * horizontalScale, height(i, j), i * horizontalScale)
//   uv(i, j)      = (j / (width - 1), i / (height - 1))
// so the field spans x in [0, (width-1)*s] and z in [0, (height-1)*s]. A renderer that uploads
// heights() as an R32F texture row 0 first samples it with exactly these uvs (no flip).
//
// Image sources use their first channel only: a paletted grey BMP comes from OpenImageIO as RGB
// with R = G = B, and for RGB(A) height maps the first channel is the height by convention.
class Heightfield {
public:
    // An empty field (width() == 0); every other constructor yields at least 2x2 samples.
    Heightfield() = default;

    // Reads any image OpenImageIO reads (8-bit BMP/PNG, 16-bit PNG/TIFF, float TIFF/EXR). Throws
    // Error naming the path and the problem (unreadable, too small, too large, NaN/Inf sample).
    static Heightfield load(const std::filesystem::path& path, const HeightfieldDesc& desc = {});

    // From an image in memory; sourceName is used in error messages.
    static Heightfield fromImage(const Image& image, const HeightfieldDesc& desc = {},
                                 std::string_view sourceName = "image");

    // From width * height float samples in row-major order (row i at samples[i * width]). The
    // defaults are those of a float source (verticalScale 1, offset 0).
    static Heightfield fromSamples(int width, int height, std::span<const float> samples,
                                   const HeightfieldDesc& desc = {},
                                   std::string_view sourceName = "memory");
    // The same, taking ownership of the samples: no copy, which matters at 8k x 8k and above.
    static Heightfield fromSamples(int width, int height, std::vector<float>&& samples,
                                   const HeightfieldDesc& desc = {},
                                   std::string_view sourceName = "memory");

    // Samples per row, i.e. number of columns j (>= 2; 0 when empty).
    int width() const { return m_width; }
    // Number of rows i (>= 2; 0 when empty).
    int height() const { return m_height; }
    bool empty() const { return m_width == 0; }
    // World units between neighbouring samples along x and z.
    float horizontalScale() const { return m_horizontalScale; }
    // The vertical scale and offset that were applied (after defaults and normalisation).
    float verticalScale() const { return m_verticalScale; }
    float offset() const { return m_offset; }
    // Pixel type of the source (F32 for memory sources).
    PixelType sourceType() const { return m_sourceType; }

    // World height of row i, column j (no bounds check beyond an assert).
    float sample(int i, int j) const { return m_heights[std::size_t(i) * m_width + j]; }
    // All world heights, row-major, width() * height() values.
    std::span<const float> heights() const { return m_heights; }
    // Lowest and highest world height.
    float minHeight() const { return m_minHeight; }
    float maxHeight() const { return m_maxHeight; }

    // World extent along x: (width - 1) * horizontalScale.
    float worldWidth() const { return float(m_width - 1) * m_horizontalScale; }
    // World extent along z: (height - 1) * horizontalScale.
    float worldDepth() const { return float(m_height - 1) * m_horizontalScale; }
    // Corners of the world bounding box: (0, minHeight, 0) and (worldWidth, maxHeight, worldDepth).
    glm::vec3 worldMin() const { return {0.0f, m_minHeight, 0.0f}; }
    glm::vec3 worldMax() const { return {worldWidth(), m_maxHeight, worldDepth()}; }

    // World position of sample (i, j) by the mapping above.
    glm::vec3 position(int i, int j) const {
        return {float(j) * m_horizontalScale, sample(i, j), float(i) * m_horizontalScale};
    }
    // Texture coordinate of sample (i, j) by the mapping above.
    glm::vec2 uv(int i, int j) const {
        return {float(j) / float(m_width - 1), float(i) / float(m_height - 1)};
    }
    // Smooth unit normal at sample (i, j): central differences of the heights, one-sided at the
    // border. TerrainMesh uses the same formula.
    glm::vec3 normal(int i, int j) const;

    // Bilinear world height at world (x, z). Outside the field the query is clamped to the
    // nearest border point, so a camera flying past the edge sees the edge height. Never throws.
    float heightAt(float x, float z) const;
    // Bilinear world height at continuous sample coordinates (column u, row v), clamped like
    // heightAt: what a shader's GL_LINEAR fetch of the height texture returns at uv
    // ((u + 0.5) / width, (v + 0.5) / height). Integer (u, v) give sample(v, u) exactly.
    float heightAtSample(float u, float v) const;
    // Unit normal at world (x, z): the bilinear blend of the four surrounding sample normals,
    // renormalised (matches the smooth shading of the mesh); clamped at the border like heightAt.
    glm::vec3 normalAt(float x, float z) const;

private:
    static Heightfield build(int width, int height, std::vector<float> heights, float hScale,
                             float vScale, float offset, PixelType type);

    int m_width = 0;
    int m_height = 0;
    float m_horizontalScale = HeightfieldDesc::kDefaultHorizontalScale;
    float m_verticalScale = 1.0f;
    float m_offset = 0.0f;
    PixelType m_sourceType = PixelType::F32;
    float m_minHeight = 0.0f;
    float m_maxHeight = 0.0f;
    std::vector<float> m_heights;
};

} // namespace terrain
