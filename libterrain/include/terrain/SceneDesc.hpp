#pragma once

#include <terrain/CameraDesc.hpp>
#include <terrain/LightDesc.hpp>
#include <terrain/PostDesc.hpp>
#include <terrain/ReflectionDesc.hpp>
#include <terrain/ShadowDesc.hpp>
#include <terrain/SkyboxDesc.hpp>
#include <terrain/TerrainDesc.hpp>
#include <terrain/WaterDesc.hpp>
#include <terrain/WeatherDesc.hpp>

#include <glm/vec3.hpp>

#include <filesystem>
#include <string>
#include <string_view>

namespace terrain {

class Heightfield;

// Every hyperparameter of a Scene, with the reference engine's defaults.
struct SceneDesc {
    CameraDesc camera{};
    LightDesc light{};
    SkyboxDesc skybox{};
    TerrainDesc terrain{};
    WaterDesc water{};
    ReflectionDesc reflection{};
    ShadowDesc shadow{};
    WeatherDesc weather{};
    PostDesc post{};
    glm::vec3 clearColour{0.0f, 0.0f, 0.0f}; // behind everything (the sky covers it)

    // The reference engine's scene from its data files in `folder` (heightmap.bmp, terrain.bmp,
    // detail.bmp, water.bmp, skybox/SkyBox0..4.bmp, rain.png, fog.png), with its defaults:
    // referenceData(folder) in the reference look.
    static SceneDesc referenceAssets(const std::filesystem::path& folder);
    // The reference engine's data files and numbers (camera, speeds and distances kept as they
    // are for its own map, not fitted), in this library's modern look.
    static SceneDesc referenceData(const std::filesystem::path& folder);

    // This desc with the reference's shading: no HDR, tone mapping or FXAA, the gradient sky
    // without clouds or haze, the terrain's smooth colour bands with per-vertex normals, water
    // without ripples, refraction, foam or microfacet glint, an sRGB8 reflection, particles
    // neither soft nor streaked, and the reference's light (-10, 6, -10).
    // Data, camera and every other key are kept, so the same scene compares before and after
    // the modern look (referenceAssets applies it).
    SceneDesc withReferenceLook() const;

    // The camera desc with collision's water level taken from water.level.
    CameraDesc cameraDesc() const;

    // This desc with every Fitted value that follows the terrain resolved for `field` (given
    // values are kept): distances, speeds and sizes scale with the terrain's extent relative to
    // the island's 12.8 units, colouring bands and water depth with its relief above the water,
    // the water sits at sea level 0 for a georeferenced field, and the camera frames a heightmap
    // from a three-quarter view (docs/configuration.md lists which keys follow). The island at
    // its default size gets exactly the reference's values. Scene does this itself; a caller
    // needs it to see what a Scene will use (--print-config) or to place a Camera before one.
    SceneDesc fittedTo(const Heightfield& field) const;
    // This desc with every value that follows the terrain given its island value, so no fit
    // changes it (referenceAssets does this: the reference's numbers are for its own map).
    SceneDesc pinned() const;

    // Validates every component; throws Error naming the field at fault.
    void validate() const;

    // Reads a JSON configuration: keys as in docs/configuration.md, any subset (the rest keep
    // their defaults). Relative asset paths resolve against the file's folder. Throws Error
    // naming the file and the JSON path of an unknown key, a wrong type or an invalid value.
    static SceneDesc load(const std::filesystem::path& path);
    // The same from text; `sourceName` names it in errors, `baseDir` anchors relative paths.
    static SceneDesc fromJson(std::string_view json, const std::string& sourceName = "config",
                              const std::filesystem::path& baseDir = {});
    // How toJson writes file paths: as given, or their file name alone (for a file handed to
    // others, such as an export's record of its scene, which should not reveal local folders).
    enum class PathForm { AsGiven, FileNameOnly };
    // Every key with its value, as JSON (pretty-printed). fromJson(toJson()) == *this. Throws
    // Error naming the key of a path that is not UTF-8 (JSON text cannot hold it).
    std::string toJson(PathForm paths = PathForm::AsGiven) const;
    // Writes toJson() atomically (temporary file + rename). Throws Error naming the path.
    void save(const std::filesystem::path& path) const;
    // Overrides one key from text, as `--set water.grid=200` does: `keyPath` is a dotted JSON
    // path, `value` JSON (a bare word counts as a string). Validates the result; throws Error
    // naming the key.
    void set(std::string_view keyPath, std::string_view value);
    // The configuration reference (Markdown): every key, its type, default and meaning.
    static std::string configurationReference();

    // Every key equal (paths compared as paths, so any path, UTF-8 or not, compares).
    friend bool operator==(const SceneDesc& a, const SceneDesc& b);
};

} // namespace terrain
