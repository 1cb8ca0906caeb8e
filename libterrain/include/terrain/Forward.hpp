#pragma once

// Declarations of every public libterrain type, for headers that name them without needing their
// definitions (a member pointer, a parameter by reference): including this instead of the
// type's own header keeps an application's rebuilds small. The aliases GroundHeightQuery and
// LogHandler are std::function types; include their headers for them.

namespace terrain {

class Camera;
class EglContext;
class Error;
class FogSimulation;
class Frustum;
class GlContext;
class GlfwContext;
class HeightTileCache;
class HeightTileSource;
class Heightfield;
class HeightfieldSource;
class Image;
class LodQuadtree;
class OffscreenContext;
class OsMesaContext;
class RainSimulation;
class ReflectionPass;
class Scene;
class ShadowPass;
class Skybox;
class Terrain;
class TerrainMesh;
class Water;
class WeatherSystem;

struct CameraDesc;
struct ContextDesc;
struct Extent;
struct FogDesc;
struct FogState;
struct FrameInputs;
struct FrameTimings;
struct Georeference;
struct GerstnerGrid;
struct GerstnerGridOutput;
struct GerstnerSample;
struct GerstnerWave;
struct GerstnerWaves;
struct GltfExportDesc;
struct GltfExportStats;
struct HeightTile;
struct HeightTileCacheDesc;
struct HeightTileCacheStats;
struct HeightTileKey;
struct HeightTileSourceInfo;
struct HeightfieldDesc;
struct HeightfieldSourceInfo;
struct ImageLoadOptions;
struct IslandDesc;
struct LightDesc;
struct LodPatch;
struct LodQuadtreeDesc;
struct LodScreen;
struct LodSelection;
struct LodSettings;
struct MorphedVertex;
struct ParticleInstance;
struct PostDesc;
struct RainDesc;
struct ReflectionDesc;
struct RenderView;
struct SceneDesc;
struct ShadowDesc;
struct SkyboxDesc;
struct TerrainDesc;
struct TerrainStreamingDesc;
struct TerrainStreamingStats;
struct TerrainMeshDesc;
struct TerrainVertex;
struct TileExportDesc;
struct TileExportStats;
struct WaterDesc;
struct WeatherDesc;

template <typename T>
class Fitted;

enum class Backend;
enum class EglPlatform;
enum class ErrorCode;
enum class Key;
enum class KeyAction;
enum class LogLevel;
enum class PixelType;
enum class SkyModel;
enum class SpawnDistribution;
enum class TerrainDebugView;
enum class ToneMapping;

} // namespace terrain
