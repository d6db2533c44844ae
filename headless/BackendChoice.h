#ifndef OSGRT_HEADLESS_BACKENDCHOICE_H
#define OSGRT_HEADLESS_BACKENDCHOICE_H

#include <string>

namespace osgrt
{

/** Which backend `--backend auto` means on this machine, decided without creating a context
 * and without linking any GL library (libEGL and libOSMesa are only dlopen()ed and closed):
 *   egl     when EGL lists a device that is not Mesa's software one (a GPU);
 *   osmesa  otherwise, when its twin exists (osmesaBuilt) and libOSMesa loads;
 *   egl     otherwise, when its twin exists (Mesa's surfaceless llvmpipe, Mesa 25.1 and later
 *           having dropped OSMesa);
 *   ""      when neither can run.
 * reason says which rule decided, e.g. "auto: no GPU EGL device, libOSMesa present".*/
std::string chooseAutoBackend(bool osmesaBuilt, bool eglBuilt, std::string& reason);

} // namespace osgrt

#endif
