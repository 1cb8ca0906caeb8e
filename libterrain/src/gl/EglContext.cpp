#include <terrain/EglContext.hpp>
#include <terrain/Error.hpp>

#include "gl/Gl.hpp"
#include "gl/OffscreenTarget.hpp"

#ifdef TERRAIN_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace terrain {
namespace {

std::string eglErrorName(EGLint code) {
    switch (code) {
    case EGL_SUCCESS:
        return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
        return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
        return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
        return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
        return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
        return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
        return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
        return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
        return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
        return "EGL_BAD_PARAMETER";
    default:
        return "EGL error " + std::to_string(code);
    }
}

bool hasExtension(const char* list, const char* name) {
    if (list == nullptr) {
        return false;
    }
    const std::string all = std::string(" ") + list + " ";
    return all.find(std::string(" ") + name + " ") != std::string::npos;
}

// eglTerminate ends a display for every context on it, so displays are reference-counted and
// terminated only when the last EglContext on them goes.
std::mutex g_displayMutex;
std::map<EGLDisplay, int> g_displayUsers;

void retainDisplay(EGLDisplay display) {
    std::lock_guard lock(g_displayMutex);
    ++g_displayUsers[display];
}

void releaseDisplay(EGLDisplay display) {
    std::lock_guard lock(g_displayMutex);
    if (--g_displayUsers[display] == 0) {
        g_displayUsers.erase(display);
        eglTerminate(display);
    }
}

struct OpenedDisplay {
    EGLDisplay display = EGL_NO_DISPLAY;
    EglPlatform platform = EglPlatform::Surfaceless;
    int device = -1;         // index in eglQueryDevicesEXT's list, on the device platform
    std::string description; // EglContext::deviceDescription
};

// The machine's EGL devices, or none (with the reason) when the library cannot list them.
struct DeviceList {
    std::vector<EGLDeviceEXT> devices;
    PFNEGLQUERYDEVICESTRINGEXTPROC queryString = nullptr;
    std::string why;
};

DeviceList listDevices() {
    DeviceList list;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(client, "EGL_EXT_platform_device") ||
        (!hasExtension(client, "EGL_EXT_device_enumeration") &&
         !hasExtension(client, "EGL_EXT_device_base"))) {
        list.why = "the EGL library has no device platform (EGL_EXT_platform_device)";
        return list;
    }
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    list.queryString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    if (queryDevices == nullptr || list.queryString == nullptr) {
        list.why = "eglQueryDevicesEXT is missing";
        return list;
    }
    EGLint count = 0;
    if (queryDevices(0, nullptr, &count) != EGL_TRUE || count <= 0) {
        list.why = "no EGL devices found";
        return list;
    }
    list.devices.resize(std::size_t(count));
    if (queryDevices(count, list.devices.data(), &count) != EGL_TRUE) {
        list.devices.clear();
        list.why = "eglQueryDevicesEXT failed (" + eglErrorName(eglGetError()) + ")";
        return list;
    }
    list.devices.resize(std::size_t(count));
    return list;
}

bool isSoftware(const DeviceList& list, std::size_t i) {
    return hasExtension(list.queryString(list.devices[i], EGL_EXTENSIONS),
                        "EGL_MESA_device_software");
}

// "device 0 (/dev/dri/renderD128)": the DRM render node where the device has one
// (EGL_EXT_device_drm_render_node), else its DRM node, else whether it is software.
std::string describeDevice(const DeviceList& list, std::size_t i) {
    const char* extensions = list.queryString(list.devices[i], EGL_EXTENSIONS);
    const char* node = nullptr;
#ifdef EGL_DRM_RENDER_NODE_FILE_EXT
    if (hasExtension(extensions, "EGL_EXT_device_drm_render_node")) {
        node = list.queryString(list.devices[i], EGL_DRM_RENDER_NODE_FILE_EXT);
    }
#endif
    if (node == nullptr && hasExtension(extensions, "EGL_EXT_device_drm")) {
        node = list.queryString(list.devices[i], EGL_DRM_DEVICE_FILE_EXT);
    }
    const std::string what = node != nullptr       ? std::string(node)
                             : isSoftware(list, i) ? std::string("software")
                                                   : std::string("no DRM node");
    return "device " + std::to_string(i) + " (" + what + ")";
}

bool initialise(EGLDisplay display, std::string& why) {
    if (display == EGL_NO_DISPLAY) {
        why = "no display (" + eglErrorName(eglGetError()) + ")";
        return false;
    }
    EGLint major = 0;
    EGLint minor = 0;
    if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
        why = "eglInitialize failed (" + eglErrorName(eglGetError()) + ")";
        return false;
    }
    return true;
}

// Device `index` of the list, or (index -1) a GPU device when one is there (requireHardware),
// else any device.
bool openDevice(int index, bool requireHardware, OpenedDisplay& out, std::string& why) {
    const DeviceList list = listDevices();
    if (list.devices.empty()) {
        why = list.why;
        return false;
    }
    if (index >= int(list.devices.size())) {
        throw Error(ErrorCode::InvalidValue, "EGL: device " + std::to_string(index) +
                                                 " asked for (ContextDesc::eglDevice or "
                                                 "TERRAIN_EGL_DEVICE), but this machine has " +
                                                 std::to_string(list.devices.size()) + " (0-" +
                                                 std::to_string(list.devices.size() - 1) + ")");
    }
    std::string reasons;
    for (std::size_t i = 0; i < list.devices.size(); ++i) {
        if (index >= 0 && i != std::size_t(index)) {
            continue;
        }
        if (index < 0 && requireHardware && isSoftware(list, i)) {
            reasons += " device " + std::to_string(i) + " is software;";
            continue;
        }
        EGLDisplay display =
            eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, list.devices[i], nullptr);
        std::string failure;
        if (initialise(display, failure)) {
            out = {display, EglPlatform::Device, int(i), describeDevice(list, i)};
            return true;
        }
        reasons += " device " + std::to_string(i) + ": " + failure + ";";
    }
    why = "no usable " + std::string(requireHardware && index < 0 ? "hardware " : "") +
          "EGL device:" + reasons;
    return false;
}

bool openSurfaceless(OpenedDisplay& out, std::string& why) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(client, "EGL_MESA_platform_surfaceless")) {
        why = "the EGL library has no surfaceless platform (EGL_MESA_platform_surfaceless)";
        return false;
    }
    EGLDisplay display =
        eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (!initialise(display, why)) {
        why = "surfaceless platform: " + why;
        return false;
    }
    out = {display, EglPlatform::Surfaceless, -1, "surfaceless"};
    return true;
}

EglPlatform platformFromEnvironment(EglPlatform requested) {
    if (requested != EglPlatform::Auto) {
        return requested;
    }
    const char* value = std::getenv("TERRAIN_EGL_PLATFORM");
    if (value == nullptr || *value == '\0') {
        return EglPlatform::Auto;
    }
    const std::string text(value);
    if (text == "device") {
        return EglPlatform::Device;
    }
    if (text == "surfaceless") {
        return EglPlatform::Surfaceless;
    }
    throw Error(ErrorCode::InvalidValue,
                "TERRAIN_EGL_PLATFORM='" + text + "' is unknown; use device or surfaceless");
}

// ContextDesc::eglDevice, or TERRAIN_EGL_DEVICE when set.
int deviceFromEnvironment(int requested) {
    const char* value = std::getenv("TERRAIN_EGL_DEVICE");
    if (value == nullptr || *value == '\0') {
        return requested;
    }
    const std::string text(value);
    char* end = nullptr;
    const long index = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0' || index < 0 || index > 1000) {
        throw Error(ErrorCode::InvalidValue,
                    "TERRAIN_EGL_DEVICE='" + text + "' is not a device index (0, 1, ...)");
    }
    return int(index);
}

OpenedDisplay openDisplay(EglPlatform requested, int requestedDevice) {
    OpenedDisplay opened;
    std::string deviceWhy;
    std::string surfacelessWhy;
    const int device = deviceFromEnvironment(requestedDevice);
    if (device < -1) {
        throw Error(ErrorCode::InvalidValue, "ContextDesc::eglDevice must be -1 (choose) or a "
                                             "device index, got " +
                                                 std::to_string(device));
    }
    const EglPlatform platform = platformFromEnvironment(requested);
    if (device >= 0) {
        // A device named by index is on the device platform, whatever Auto would choose.
        if (platform == EglPlatform::Surfaceless) {
            throw Error(ErrorCode::InvalidValue,
                        "EGL: device " + std::to_string(device) +
                            " asked for on the surfaceless platform, which has no devices");
        }
        if (openDevice(device, false, opened, deviceWhy)) {
            return opened;
        }
        throw Error(ErrorCode::Gl, "EGL: " + deviceWhy);
    }
    switch (platform) {
    case EglPlatform::Device:
        if (openDevice(-1, false, opened, deviceWhy)) {
            return opened;
        }
        throw Error(ErrorCode::Gl, "EGL: " + deviceWhy);
    case EglPlatform::Surfaceless:
        if (openSurfaceless(opened, surfacelessWhy)) {
            return opened;
        }
        throw Error(ErrorCode::Gl, "EGL: " + surfacelessWhy);
    case EglPlatform::Auto:
        // A GPU device first (the NVIDIA path), then Mesa's surfaceless platform, then any device.
        if (openDevice(-1, true, opened, deviceWhy) || openSurfaceless(opened, surfacelessWhy) ||
            openDevice(-1, false, opened, deviceWhy)) {
            return opened;
        }
        throw Error(ErrorCode::Gl, "EGL: " + deviceWhy + "; " + surfacelessWhy);
    }
    throw Error(ErrorCode::Gl, "EGL: unknown platform");
}

} // namespace

struct EglContext::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EglPlatform platform = EglPlatform::Surfaceless;
    int device = -1;
    std::string description;
};

EglContext::EglContext(const ContextDesc& desc, EglPlatform platform)
    : m_impl(std::make_unique<Impl>()) {
    gl::checkTargetSize({desc.width, desc.height}, "EGL context");
    const OpenedDisplay opened = openDisplay(platform, desc.eglDevice);
    m_impl->display = opened.display;
    m_impl->platform = opened.platform;
    m_impl->device = opened.device;
    m_impl->description = opened.description;
    retainDisplay(m_impl->display);
    try {
        const char* extensions = eglQueryString(m_impl->display, EGL_EXTENSIONS);
        if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
            throw Error(ErrorCode::Gl,
                        "EGL: the display cannot make a context current without a surface "
                        "(EGL_KHR_surfaceless_context missing)");
        }
        if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
            throw Error(ErrorCode::Gl, "EGL: desktop OpenGL is not available (eglBindAPI: " +
                                           eglErrorName(eglGetError()) + ")");
        }
        const EGLint configAttributes[] = {EGL_SURFACE_TYPE,
                                           EGL_PBUFFER_BIT,
                                           EGL_RENDERABLE_TYPE,
                                           EGL_OPENGL_BIT,
                                           EGL_RED_SIZE,
                                           8,
                                           EGL_GREEN_SIZE,
                                           8,
                                           EGL_BLUE_SIZE,
                                           8,
                                           EGL_ALPHA_SIZE,
                                           8,
                                           EGL_DEPTH_SIZE,
                                           24,
                                           EGL_NONE};
        EGLConfig config = nullptr;
        EGLint configCount = 0;
        if (eglChooseConfig(m_impl->display, configAttributes, &config, 1, &configCount) !=
                EGL_TRUE ||
            configCount == 0) {
            if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
                throw Error(ErrorCode::Gl, "EGL: no RGBA8 + depth 24 OpenGL config (" +
                                               eglErrorName(eglGetError()) + ")");
            }
            config = EGL_NO_CONFIG_KHR;
        }
        // A context the driver tells of resets (GlContext::contextLost) where it can; some
        // drivers refuse the attribute, so a plain context is the fallback.
        const bool robustness = hasExtension(extensions, "EGL_EXT_create_context_robustness");
        EGLint contextAttributes[] = {
            EGL_CONTEXT_MAJOR_VERSION,
            3,
            EGL_CONTEXT_MINOR_VERSION,
            3,
            EGL_CONTEXT_OPENGL_PROFILE_MASK,
            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
            EGL_CONTEXT_OPENGL_DEBUG,
            desc.debug ? EGL_TRUE : EGL_FALSE,
            robustness ? EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY_EXT : EGL_NONE,
            EGL_LOSE_CONTEXT_ON_RESET_EXT,
            EGL_NONE};
        m_impl->context =
            eglCreateContext(m_impl->display, config, EGL_NO_CONTEXT, contextAttributes);
        if (m_impl->context == EGL_NO_CONTEXT && robustness) {
            contextAttributes[8] = EGL_NONE;
            m_impl->context =
                eglCreateContext(m_impl->display, config, EGL_NO_CONTEXT, contextAttributes);
        }
        if (m_impl->context == EGL_NO_CONTEXT) {
            throw Error(ErrorCode::Gl, "EGL: cannot create an OpenGL 3.3 core context (" +
                                           eglErrorName(eglGetError()) + ")");
        }
        makeCurrentImpl();
        finishCreation(desc.debug);
        createTarget({desc.width, desc.height});
    } catch (...) {
        releaseCurrentTable();
        if (m_impl->context != EGL_NO_CONTEXT) {
            eglMakeCurrent(m_impl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            eglDestroyContext(m_impl->display, m_impl->context);
        }
        releaseDisplay(m_impl->display);
        throw;
    }
}

EglContext::~EglContext() {
    try {
        makeCurrent();
        destroyTarget();
    } catch (const Error&) {
        // The context is gone with the display; its objects go with it.
    }
    releaseCurrentTable();
    eglMakeCurrent(m_impl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(m_impl->display, m_impl->context);
    releaseDisplay(m_impl->display);
}

void EglContext::makeCurrentImpl() {
    // EGL skips eglMakeCurrent for a context it believes current, but OSMesa (another Mesa
    // front-end on the same dispatch) may have taken the thread since: unbind first then.
    if (!wasLastCurrent() && eglGetCurrentContext() == m_impl->context) {
        eglMakeCurrent(m_impl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (eglMakeCurrent(m_impl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, m_impl->context) !=
        EGL_TRUE) {
        throw Error(ErrorCode::Gl,
                    "EGL: eglMakeCurrent failed (" + eglErrorName(eglGetError()) + ")");
    }
}

GlContext::ProcAddress EglContext::getProcAddress(const char* name) const {
    return eglGetProcAddress(name);
}

EglPlatform EglContext::platform() const {
    return m_impl->platform;
}

int EglContext::deviceIndex() const {
    return m_impl->device;
}

std::string EglContext::deviceDescription() const {
    return m_impl->description;
}

std::vector<std::string> EglContext::devices() {
    const DeviceList list = listDevices();
    std::vector<std::string> out;
    for (std::size_t i = 0; i < list.devices.size(); ++i) {
        out.push_back(describeDevice(list, i));
    }
    return out;
}

} // namespace terrain

#else // !TERRAIN_HAVE_EGL

namespace terrain {

struct EglContext::Impl {};

EglContext::EglContext(const ContextDesc&, EglPlatform) {
    throw Error(ErrorCode::Gl,
                "EGL: libterrain was built without EGL (install libegl-dev and rebuild)");
}
EglContext::~EglContext() = default;
void EglContext::makeCurrentImpl() {}
GlContext::ProcAddress EglContext::getProcAddress(const char*) const {
    return nullptr;
}
EglPlatform EglContext::platform() const {
    return EglPlatform::Auto;
}
int EglContext::deviceIndex() const {
    return -1;
}
std::string EglContext::deviceDescription() const {
    return {};
}
std::vector<std::string> EglContext::devices() {
    return {};
}

} // namespace terrain

#endif
