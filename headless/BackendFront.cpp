#include "headless/BackendFront.h"

#include "headless/BackendChoice.h"

#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace osgrt
{

namespace
{

const int usageExitCode = 2; // cli::usageExitCode, without linking the cli library's OSG

std::string ownPath()
{
    char path[PATH_MAX];
    const ssize_t length = readlink("/proc/self/exe", path, sizeof(path) - 1);
    if (length <= 0) return std::string();
    return std::string(path, size_t(length));
}

bool isBackendName(const std::string& name)
{
    return name == "auto" || name == "osmesa" || name == "egl";
}

} // namespace

int runBackendTwin(int argc, char** argv, const char* program, int noContextExitCode)
{
    std::vector<char*> arguments;
    arguments.push_back(argv[0]);
    std::string requested, chosenBy;
    for (int index = 1; index < argc; ++index)
    {
        if (std::strcmp(argv[index], "--backend") != 0)
        {
            arguments.push_back(argv[index]);
            continue;
        }
        if (index + 1 >= argc)
        {
            std::cerr << program << ": --backend needs a value: auto, osmesa or egl (see "
                      << program << " --help)" << std::endl;
            return usageExitCode;
        }
        requested = argv[++index];
        chosenBy = "--backend " + requested;
        if (!isBackendName(requested))
        {
            std::cerr << program << ": --backend: '" << requested
                      << "' is not auto, osmesa or egl (see " << program << " --help)" << std::endl;
            return usageExitCode;
        }
    }
    arguments.push_back(nullptr);

    if (requested.empty())
    {
        const char* fromEnvironment = std::getenv("OSGRT_BACKEND");
        requested = fromEnvironment && *fromEnvironment ? fromEnvironment : "auto";
        chosenBy = "OSGRT_BACKEND=" + requested;
        if (!isBackendName(requested))
        {
            std::cerr << program << ": OSGRT_BACKEND='" << requested
                      << "' is not auto, osmesa or egl" << std::endl;
            return usageExitCode;
        }
    }

    const std::string self = ownPath();
    if (self.empty())
    {
        std::cerr << program
                  << ": cannot find its own executable (/proc/self/exe): " << std::strerror(errno)
                  << std::endl;
        return noContextExitCode;
    }
    const std::string osmesaTwin = self + "-osmesa", eglTwin = self + "-egl";
    std::string backend = requested;
    if (backend == "auto")
    {
        backend = chooseAutoBackend(access(osmesaTwin.c_str(), X_OK) == 0,
                                    access(eglTwin.c_str(), X_OK) == 0, chosenBy);
        if (backend.empty())
        {
            std::cerr << program << ": no backend can render here (" << chosenBy << "): neither '"
                      << osmesaTwin << "' nor '" << eglTwin << "' runs" << std::endl;
            return noContextExitCode;
        }
    }

    const std::string twin = backend == "osmesa" ? osmesaTwin : eglTwin;
    setenv("OSGRT_BACKEND_CHOSEN_BY", chosenBy.c_str(), 1);
    execv(twin.c_str(), arguments.data());
    std::cerr << program << ": cannot run the " << backend << " backend '" << twin
              << "': " << std::strerror(errno) << std::endl;
    return noContextExitCode;
}

} // namespace osgrt
