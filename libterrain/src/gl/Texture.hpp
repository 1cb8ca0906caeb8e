#pragma once

#include "gl/GlHandle.hpp"
#include "gl/TextureUnit.hpp"

#include <terrain/Image.hpp>

#include <array>
#include <span>

namespace terrain::gl {

struct TextureDeleter {
    static constexpr GLenum kLabelType = GL_TEXTURE;
    static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};

struct TextureOptions {
    bool srgb = false;   // colour data stored in sRGB (decoded to linear when sampled)
    bool mipmaps = true; // build a mipmap chain and filter trilinearly
    GLenum wrap = GL_REPEAT;
    GLenum minFilter = 0; // 0: GL_LINEAR_MIPMAP_LINEAR with mipmaps, else GL_LINEAR
    GLenum magFilter = GL_LINEAR;
};

// A texture object of one target (2D, cube map, 2D depth). Images are uploaded with their first
// row at t = 0, so texture coordinates index rows as the image file stores them.
class Texture : public GlHandle<TextureDeleter> {
public:
    Texture() = default;
    // 2D texture from an image of 1-4 channels at its pixel type (8-bit, 16-bit or float).
    static Texture create2D(const Image& image, const TextureOptions& options = {});
    // 2D array texture (sampler2DArray), one layer per image; all images the same size, channel
    // count and pixel type.
    static Texture create2DArray(std::span<const Image> layers, const TextureOptions& options = {});
    // Uninitialised 2D storage, e.g. a colour render target.
    static Texture
    createStorage2D(int width, int height, GLenum internalFormat, GLenum format, GLenum type,
                    const TextureOptions& options = {.mipmaps = false, .wrap = GL_CLAMP_TO_EDGE});
    // Uninitialised 2D array storage of `layers` layers (sampler2DArray), e.g. a tile cache.
    static Texture createStorage2DArray(int width, int height, int layers, GLenum internalFormat,
                                        GLenum format, GLenum type,
                                        const TextureOptions& options = {.mipmaps = false,
                                                                         .wrap = GL_CLAMP_TO_EDGE});
    // Depth texture for shadow maps; `compare` enables hardware depth comparison (sampler2DShadow).
    static Texture createDepth(int width, int height, bool compare);
    // Cube map from six faces in GL order +X, -X, +Y, -Y, +Z, -Z; all faces square and equal.
    static Texture createCube(const std::array<const Image*, 6>& faces, bool srgb);

    // Uninitialised cube map storage of `size`^2 per face, e.g. GL_RGBA16F for a baked sky.
    static Texture createCubeStorage(int size, GLenum internalFormat);

    GLenum target() const { return m_target; }
    int width() const { return m_width; }
    int height() const { return m_height; }
    void bind(TextureUnit unit) const;

private:
    Texture(GLuint id, GLenum target, int width, int height)
        : GlHandle(id)
        , m_target(target)
        , m_width(width)
        , m_height(height) {}
    GLenum m_target = GL_TEXTURE_2D;
    int m_width = 0;
    int m_height = 0;
};

// Binds a texture known only by its GL name (another component's, through its public accessor)
// to `unit`.
void bindTexture(GLenum target, GLuint name, TextureUnit unit);

// GL internal format, format and type for an image's channel count and pixel type.
struct TextureFormat {
    GLenum internalFormat;
    GLenum format;
    GLenum type;
};
TextureFormat textureFormatFor(const Image& image, bool srgb);

} // namespace terrain::gl
