#include "headless/EGLDisplayChoice.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>
#include <vector>

namespace osgrt
{

namespace
{

bool hasExtension(const char* extensions, const char* name)
{
    if (!extensions) return false;
    const size_t length = std::strlen(name);
    for (const char* at = std::strstr(extensions, name); at; at = std::strstr(at + 1, name))
        if ((at == extensions || at[-1] == ' ') && (at[length] == ' ' || at[length] == '\0'))
            return true;
    return false;
}

template <typename Function> Function eglFunction(const char* name)
{
    return reinterpret_cast<Function>(eglGetProcAddress(name));
}

bool initialize(EGLDisplay display, EGLDisplayChoice& choice)
{
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) return false;
    choice.display = display;
    choice.eglMajor = major;
    choice.eglMinor = minor;
    return true;
}

std::string describeDevice(EGLDeviceEXT device, size_t index, size_t count)
{
    std::ostringstream text;
    text << "device " << index << " of " << count;
    auto queryDeviceString = eglFunction<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    const char* extensions = queryDeviceString ? queryDeviceString(device, EGL_EXTENSIONS) : 0;
    if (hasExtension(extensions, "EGL_EXT_device_drm"))
        if (const char* file = queryDeviceString(device, EGL_DRM_DEVICE_FILE_EXT))
            text << " (" << file << ")";
    if (hasExtension(extensions, "EGL_MESA_device_software")) text << " (Mesa software)";
    return text.str();
}

EGLDisplayChoice choose()
{
    EGLDisplayChoice choice;
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay =
        eglFunction<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (!getPlatformDisplay)
    {
        choice.error = "this EGL has no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)";
        return choice;
    }

    std::vector<EGLDeviceEXT> devices;
    auto queryDevices = eglFunction<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    auto queryDeviceString = eglFunction<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    EGLint count = 0;
    if (hasExtension(clientExtensions, "EGL_EXT_platform_device") && queryDevices &&
        queryDeviceString && queryDevices(0, 0, &count) && count > 0)
    {
        devices.resize(size_t(count));
        if (!queryDevices(count, devices.data(), &count)) count = 0;
        devices.resize(size_t(count));
    }

    if (const char* requested = std::getenv("OSGRT_EGL_DEVICE"))
    {
        char* end = 0;
        const long index = std::strtol(requested, &end, 10);
        if (*requested == '\0' || *end != '\0' || index < 0 || size_t(index) >= devices.size())
        {
            std::ostringstream text;
            text << "OSGRT_EGL_DEVICE='" << requested << "' names no EGL device: EGL lists "
                 << devices.size() << " (EGL_EXT_device_enumeration), numbered from 0";
            choice.error = text.str();
            return choice;
        }
        if (!initialize(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[size_t(index)], 0),
                        choice))
        {
            choice.error = "eglInitialize failed on EGL device " + std::string(requested);
            return choice;
        }
        choice.platform = describeDevice(devices[size_t(index)], size_t(index), devices.size());
        return choice;
    }

    for (size_t index = 0; index < devices.size(); ++index)
    {
        const char* extensions = queryDeviceString(devices[index], EGL_EXTENSIONS);
        if (hasExtension(extensions, "EGL_MESA_device_software")) continue;
        if (initialize(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[index], 0), choice))
        {
            choice.platform = describeDevice(devices[index], index, devices.size());
            return choice;
        }
    }

    if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless") &&
        initialize(getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, 0),
                   choice))
    {
        choice.platform = "surfaceless (EGL_MESA_platform_surfaceless)";
        return choice;
    }

    std::ostringstream text;
    text << "EGL offers no display to render on without a window system: no hardware device "
            "(EGL_EXT_platform_device lists "
         << devices.size() << ") and no EGL_MESA_platform_surfaceless (client extensions: "
         << (clientExtensions ? clientExtensions : "none") << ")";
    choice.error = text.str();
    return choice;
}

} // namespace

const EGLDisplayChoice& chooseEGLDisplay()
{
    static std::once_flag once;
    static EGLDisplayChoice choice;
    std::call_once(once, [] { choice = choose(); });
    return choice;
}

} // namespace osgrt
