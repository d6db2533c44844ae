// The front executable of a headless tool: see runBackendTwin() in BackendFront.h. Compiled
// once per tool by osgrt_add_headless_executable() (headless/CMakeLists.txt), which defines the
// tool's name and its "no context" exit status.
#include "headless/BackendFront.h"

int main(int argc, char** argv)
{
    return osgrt::runBackendTwin(argc, argv, OSGRT_FRONT_PROGRAM, OSGRT_FRONT_NO_CONTEXT_EXIT);
}
