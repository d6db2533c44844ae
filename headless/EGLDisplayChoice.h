#ifndef OSGRT_HEADLESS_EGLDISPLAYCHOICE_H
#define OSGRT_HEADLESS_EGLDISPLAYCHOICE_H

#include <string>

namespace osgrt
{

/** An initialized EGL display for offscreen desktop OpenGL, and how it was found.*/
struct EGLDisplayChoice
{
    void* display = nullptr; ///< an EGLDisplay (a pointer in every EGL), null when none was found
    int eglMajor = 0;
    int eglMinor = 0;
    std::string platform; ///< e.g. "device 0 of 2 (/dev/dri/renderD128)" or "surfaceless"
    std::string error;    ///< why display is null
};

/** The display the EGL backend renders on, chosen once per process:
 * 1. OSGRT_EGL_DEVICE=N: device N of EGL_EXT_device_enumeration, whatever it is;
 * 2. otherwise the first device (EGL_EXT_platform_device) that is not Mesa's software device
 *    (EGL_MESA_device_software): NVIDIA's driver, or a GPU behind Mesa;
 * 3. otherwise Mesa's EGL_MESA_platform_surfaceless (llvmpipe when there is no GPU).
 * Neither needs an X server or a window system.*/
const EGLDisplayChoice& chooseEGLDisplay();

} // namespace osgrt

#endif
