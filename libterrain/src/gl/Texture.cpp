#include "gl/Texture.hpp"

#include <terrain/Error.hpp>

#include "core/MipChain.hpp"

#include <string>
#include <vector>

namespace terrain::gl {

TextureFormat textureFormatFor(const Image& image, bool srgb) {
    static constexpr GLenum kFormats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    const GLenum format = kFormats[image.channels() - 1];
    switch (image.pixelType()) {
    case PixelType::U8: {
        static constexpr GLenum kLinear[] = {GL_R8, GL_RG8, GL_RGB8, GL_RGBA8};
        GLenum internal = kLinear[image.channels() - 1];
        if (srgb && image.channels() == 3) {
            internal = GL_SRGB8;
        } else if (srgb && image.channels() == 4) {
            internal = GL_SRGB8_ALPHA8;
        }
        return {internal, format, GL_UNSIGNED_BYTE};
    }
    case PixelType::U16: {
        static constexpr GLenum kInternal[] = {GL_R16, GL_RG16, GL_RGB16, GL_RGBA16};
        return {kInternal[image.channels() - 1], format, GL_UNSIGNED_SHORT};
    }
    case PixelType::F32: {
        static constexpr GLenum kInternal[] = {GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F};
        return {kInternal[image.channels() - 1], format, GL_FLOAT};
    }
    }
    throw Error(ErrorCode::BadData, "texture: unsupported pixel type");
}

namespace {

void applyOptions(GLenum target, const TextureOptions& options) {
    const GLenum minFilter = options.minFilter != 0 ? options.minFilter
                             : options.mipmaps      ? GL_LINEAR_MIPMAP_LINEAR
                                                    : GL_LINEAR;
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GLint(minFilter));
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GLint(options.magFilter));
    glTexParameteri(target, GL_TEXTURE_WRAP_S, GLint(options.wrap));
    glTexParameteri(target, GL_TEXTURE_WRAP_T, GLint(options.wrap));
    glTexParameteri(target, GL_TEXTURE_WRAP_R, GLint(options.wrap));
}

GLuint generate(GLenum target) {
    GLuint id = 0;
    glGenTextures(1, &id);
    glBindTexture(target, id);
    return id;
}

} // namespace

Texture Texture::create2D(const Image& image, const TextureOptions& options) {
    if (image.empty()) {
        throw Error(ErrorCode::InvalidValue,
                    "texture: cannot create a texture from an empty image");
    }
    const TextureFormat f = textureFormatFor(image, options.srgb);
    Texture texture(generate(GL_TEXTURE_2D), GL_TEXTURE_2D, image.width(), image.height());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(f.internalFormat), image.width(), image.height(), 0,
                 f.format, f.type, image.bytes().data());
    applyOptions(GL_TEXTURE_2D, options);
    // The chain is filtered on the CPU rather than by glGenerateMipmap: see MipChain.hpp.
    if (options.mipmaps) {
        const std::vector<Image> levels = terrain::detail::mipChainBelow(image, options.srgb);
        for (std::size_t i = 0; i < levels.size(); ++i) {
            const Image& level = levels[i];
            glTexImage2D(GL_TEXTURE_2D, GLint(i + 1), GLint(f.internalFormat), level.width(),
                         level.height(), 0, f.format, f.type, level.bytes().data());
        }
    }
    return texture;
}

Texture Texture::create2DArray(std::span<const Image> layers, const TextureOptions& options) {
    if (layers.empty() || layers[0].empty()) {
        throw Error(ErrorCode::InvalidValue, "texture: a 2D array needs at least one image");
    }
    const Image& first = layers[0];
    for (std::size_t i = 1; i < layers.size(); ++i) {
        const Image& layer = layers[i];
        if (layer.width() != first.width() || layer.height() != first.height() ||
            layer.channels() != first.channels() || layer.pixelType() != first.pixelType()) {
            throw Error(ErrorCode::BadData,
                        "texture array layer " + std::to_string(i) + ": " +
                            std::to_string(layer.width()) + "x" + std::to_string(layer.height()) +
                            " differs from layer 0 (" + std::to_string(first.width()) + "x" +
                            std::to_string(first.height()) + ") in size or format");
        }
    }
    const TextureFormat f = textureFormatFor(first, options.srgb);
    Texture texture(generate(GL_TEXTURE_2D_ARRAY), GL_TEXTURE_2D_ARRAY, first.width(),
                    first.height());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Level 0 of every layer, then (as in create2D, on the CPU) the levels below it.
    auto upload = [&](GLint level, int width, int height, auto&& layerImage) {
        glTexImage3D(GL_TEXTURE_2D_ARRAY, level, GLint(f.internalFormat), width, height,
                     GLsizei(layers.size()), 0, f.format, f.type, nullptr);
        for (std::size_t i = 0; i < layers.size(); ++i) {
            glTexSubImage3D(GL_TEXTURE_2D_ARRAY, level, 0, 0, GLint(i), width, height, 1, f.format,
                            f.type, layerImage(i).bytes().data());
        }
    };
    upload(0, first.width(), first.height(),
           [&](std::size_t i) -> const Image& { return layers[i]; });
    applyOptions(GL_TEXTURE_2D_ARRAY, options);
    if (options.mipmaps) {
        std::vector<std::vector<Image>> chains;
        for (const Image& layer : layers) {
            chains.push_back(terrain::detail::mipChainBelow(layer, options.srgb));
        }
        for (std::size_t level = 0; level < chains[0].size(); ++level) {
            const Image& size = chains[0][level];
            upload(GLint(level + 1), size.width(), size.height(),
                   [&](std::size_t i) -> const Image& { return chains[i][level]; });
        }
    }
    return texture;
}

Texture Texture::createStorage2D(int width, int height, GLenum internalFormat, GLenum format,
                                 GLenum type, const TextureOptions& options) {
    Texture texture(generate(GL_TEXTURE_2D), GL_TEXTURE_2D, width, height);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(internalFormat), width, height, 0, format, type, nullptr);
    applyOptions(GL_TEXTURE_2D, options);
    if (options.mipmaps) {
        glGenerateMipmap(GL_TEXTURE_2D);
    }
    return texture;
}

Texture Texture::createStorage2DArray(int width, int height, int layers, GLenum internalFormat,
                                      GLenum format, GLenum type, const TextureOptions& options) {
    Texture texture(generate(GL_TEXTURE_2D_ARRAY), GL_TEXTURE_2D_ARRAY, width, height);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GLint(internalFormat), width, height, layers, 0, format,
                 type, nullptr);
    applyOptions(GL_TEXTURE_2D_ARRAY, options);
    return texture;
}

Texture Texture::createDepth(int width, int height, bool compare) {
    Texture texture(generate(GL_TEXTURE_2D), GL_TEXTURE_2D, width, height);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, width, height, 0, GL_DEPTH_COMPONENT,
                 GL_UNSIGNED_INT, nullptr);
    const GLint filter = compare ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    // Outside the map counts as lit: clamp to a border of depth 1.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    if (compare) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    }
    return texture;
}

Texture Texture::createCube(const std::array<const Image*, 6>& faces, bool srgb) {
    const Image& first = *faces[0];
    for (std::size_t i = 0; i < faces.size(); ++i) {
        const Image& face = *faces[i];
        if (face.width() != face.height()) {
            throw Error(ErrorCode::BadData, "cube map face " + std::to_string(i) + ": " +
                                                std::to_string(face.width()) + "x" +
                                                std::to_string(face.height()) + " is not square");
        }
        if (face.width() != first.width() || face.channels() != first.channels() ||
            face.pixelType() != first.pixelType()) {
            throw Error(ErrorCode::BadData,
                        "cube map face " + std::to_string(i) + ": " + std::to_string(face.width()) +
                            "x" + std::to_string(face.height()) + " differs from face 0 (" +
                            std::to_string(first.width()) + "x" + std::to_string(first.height()) +
                            "); all six faces need the same size and format");
        }
    }
    Texture texture(generate(GL_TEXTURE_CUBE_MAP), GL_TEXTURE_CUBE_MAP, first.width(),
                    first.height());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (std::size_t i = 0; i < faces.size(); ++i) {
        const TextureFormat f = textureFormatFor(*faces[i], srgb);
        glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i), 0, GLint(f.internalFormat),
                     faces[i]->width(), faces[i]->height(), 0, f.format, f.type,
                     faces[i]->bytes().data());
    }
    applyOptions(GL_TEXTURE_CUBE_MAP, {.srgb = srgb, .mipmaps = false, .wrap = GL_CLAMP_TO_EDGE});
    return texture;
}

Texture Texture::createCubeStorage(int size, GLenum internalFormat) {
    Texture texture(generate(GL_TEXTURE_CUBE_MAP), GL_TEXTURE_CUBE_MAP, size, size);
    for (GLenum face = 0; face < 6; ++face) {
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GLint(internalFormat), size, size, 0,
                     GL_RGBA, GL_FLOAT, nullptr);
    }
    applyOptions(GL_TEXTURE_CUBE_MAP, {.mipmaps = false, .wrap = GL_CLAMP_TO_EDGE});
    return texture;
}

void bindTexture(GLenum target, GLuint name, TextureUnit unit) {
    glActiveTexture(GL_TEXTURE0 + unit.index);
    glBindTexture(target, name);
}

void Texture::bind(TextureUnit unit) const {
    glActiveTexture(GL_TEXTURE0 + unit.index);
    glBindTexture(m_target, id());
}

} // namespace terrain::gl
