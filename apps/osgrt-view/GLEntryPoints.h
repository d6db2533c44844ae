#ifndef OSGRT_VIEW_GLENTRYPOINTS_H
#define OSGRT_VIEW_GLENTRYPOINTS_H

#include <string>

namespace osgrt
{

/** The library the process's global scope resolves glGetString from, which is where OSG's GL
 * calls go (libosg binds GL from it and resolves extensions with dlsym(0, ...)): libGL.so.1
 * (GLVND, dispatching to the window's GLX or EGL context) for a window, libOSMesa if it were
 * loaded first. "unknown" when it cannot be found.*/
std::string glEntryPointLibrary();

/** Whether libOSMesa is mapped into this process at all.*/
bool osmesaLoaded();

} // namespace osgrt

#endif
