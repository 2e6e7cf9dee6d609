#include "tools/EglContext.hpp"

#include <stdexcept>
#include <vector>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

namespace ves {

namespace {

EGLDisplay openDisplay(std::string& tried)
{
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const std::string extensions = clientExtensions ? clientExtensions : "";
    // A real GPU first (EGL device platform, e.g. NVIDIA without an X server).
    if (extensions.find("EGL_EXT_platform_device") != std::string::npos) {
        auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
        EGLint count = 0;
        if (queryDevices && queryDevices(0, nullptr, &count) && count > 0) {
            std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
            queryDevices(count, devices.data(), &count);
            for (EGLDeviceEXT device : devices) {
                auto queryDeviceString =
                    reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
                const char* devExt = queryDeviceString ? queryDeviceString(device, EGL_EXTENSIONS) : nullptr;
                // Skip Mesa's software device here; surfaceless below covers it.
                if (devExt && std::string(devExt).find("EGL_MESA_device_software") != std::string::npos)
                    continue;
                EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
                EGLint major = 0, minor = 0;
                if (display != EGL_NO_DISPLAY && eglInitialize(display, &major, &minor))
                    return display;
            }
        }
        tried += "EGL device platform (no usable GPU device); ";
    }
    if (extensions.find("EGL_MESA_platform_surfaceless") != std::string::npos) {
        EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        EGLint major = 0, minor = 0;
        if (display != EGL_NO_DISPLAY && eglInitialize(display, &major, &minor))
            return display;
        tried += "Mesa surfaceless platform (eglInitialize failed); ";
    }
    return EGL_NO_DISPLAY;
}

} // namespace

EglContext::EglContext()
{
    if (!epoxy_has_egl())
        throw std::runtime_error("EGL is not available (install libegl1 and libegl-mesa0, or a GPU driver with EGL)");
    std::string tried;
    EGLDisplay display = openDisplay(tried);
    if (tried.size() >= 2)
        tried.resize(tried.size() - 2); // the last "; "
    if (display == EGL_NO_DISPLAY)
        throw std::runtime_error(
            "no headless EGL display could be opened (tried: " +
            (tried.empty() ? std::string("EGL offers no GPU device and no Mesa surfaceless platform") : tried) +
            "); install Mesa's EGL (libegl-mesa0) or a GPU driver with EGL");
    m_display = display;
    try {
        if (!eglBindAPI(EGL_OPENGL_API))
            throw std::runtime_error("EGL cannot bind the desktop OpenGL API");
        const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                        EGL_NONE};
        EGLConfig config = nullptr;
        EGLint configs = 0;
        if (!eglChooseConfig(display, configAttribs, &config, 1, &configs) || configs == 0) {
            // Surfaceless displays may offer configs without pbuffer support.
            const EGLint relaxed[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
            if (!eglChooseConfig(display, relaxed, &config, 1, &configs) || configs == 0)
                throw std::runtime_error("EGL offers no OpenGL configuration");
        }
        const EGLint contextAttribs[] = {
            EGL_CONTEXT_MAJOR_VERSION,           4,       EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
        if (context == EGL_NO_CONTEXT)
            throw std::runtime_error("EGL could not create an OpenGL 4.5 core context (the driver offers less than "
                                     "OpenGL 4.5; update Mesa or the GPU driver)");
        m_context = context;
        if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
            throw std::runtime_error("EGL could not make the context current without a surface");
    } catch (...) {
        release(); // the destructor does not run for a constructor that throws
        throw;
    }
}

void EglContext::release()
{
    auto display = static_cast<EGLDisplay>(m_display);
    if (m_context) {
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, static_cast<EGLContext>(m_context));
    }
    if (display)
        eglTerminate(display);
    m_context = nullptr;
    m_display = nullptr;
}

EglContext::~EglContext()
{
    release();
}

std::string EglContext::rendererName() const
{
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return renderer ? renderer : "unknown";
}

} // namespace ves
