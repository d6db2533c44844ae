#include "headless/BackendChoice.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <dlfcn.h>

#include <cstring>
#include <vector>

namespace osgrt
{

namespace
{

/** Whether libEGL lists a device without EGL_MESA_device_software. Only queries: no display is
 * initialized, so this is quick and leaves no driver state behind.*/
bool hasHardwareEGLDevice()
{
    void* egl = dlopen("libEGL.so.1", RTLD_LAZY | RTLD_LOCAL);
    if (!egl) return false;
    bool found = false;
    auto getProcAddress =
        reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(dlsym(egl, "eglGetProcAddress"));
    auto queryDevices =
        getProcAddress
            ? reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(getProcAddress("eglQueryDevicesEXT"))
            : nullptr;
    auto queryDeviceString = getProcAddress ? reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
                                                  getProcAddress("eglQueryDeviceStringEXT"))
                                            : nullptr;
    EGLint count = 0;
    if (queryDevices && queryDeviceString && queryDevices(0, 0, &count) && count > 0)
    {
        std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
        if (queryDevices(count, devices.data(), &count))
            for (EGLint index = 0; index < count && !found; ++index)
            {
                const char* extensions = queryDeviceString(devices[size_t(index)], EGL_EXTENSIONS);
                found = !extensions || !std::strstr(extensions, "EGL_MESA_device_software");
            }
    }
    // Vendor libraries loaded by GLVND stay; closing libEGL itself is harmless before exec.
    dlclose(egl);
    return found;
}

bool osmesaLoads()
{
    void* osmesa = dlopen("libOSMesa.so.8", RTLD_LAZY | RTLD_LOCAL);
    if (!osmesa) return false;
    dlclose(osmesa);
    return true;
}

} // namespace

std::string chooseAutoBackend(bool osmesaBuilt, bool eglBuilt, std::string& reason)
{
    if (eglBuilt && hasHardwareEGLDevice())
    {
        reason = "auto: EGL lists a GPU device";
        return "egl";
    }
    if (osmesaBuilt && osmesaLoads())
    {
        reason = "auto: no GPU EGL device, libOSMesa present";
        return "osmesa";
    }
    if (eglBuilt)
    {
        reason = osmesaBuilt ? "auto: no GPU EGL device, libOSMesa absent"
                             : "auto: no GPU EGL device, no OSMesa twin";
        return "egl";
    }
    reason = "auto: neither the osmesa nor the egl executable is installed";
    return "";
}

} // namespace osgrt
