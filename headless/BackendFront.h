#ifndef OSGRT_HEADLESS_BACKENDFRONT_H
#define OSGRT_HEADLESS_BACKENDFRONT_H

namespace osgrt
{

/** The main() of a tool's front executable (e.g. osgrt-render), which renders nothing itself
 * and links no GL library: it takes `--backend auto|osmesa|egl` out of the arguments (default:
 * $OSGRT_BACKEND, else auto; see chooseAutoBackend()) and replaces itself (execv) with its twin
 * beside it, the tool linked with that backend (osgrt-render-osmesa, osgrt-render-egl), passing
 * the other arguments and argv[0] unchanged and OSGRT_BACKEND_CHOSEN_BY saying how it chose.
 * One process can hold only one of the two, see headless/CMakeLists.txt.
 *
 * Returns only on failure: the usage exit status for a bad backend name, noContextExitCode
 * when the chosen twin is missing or cannot be started.*/
int runBackendTwin(int argc, char** argv, const char* program, int noContextExitCode);

} // namespace osgrt

#endif
