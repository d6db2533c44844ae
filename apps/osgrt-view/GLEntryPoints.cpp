#include "GLEntryPoints.h"

#include <dlfcn.h>

#include <fstream>

namespace osgrt
{

std::string glEntryPointLibrary()
{
    void* symbol = dlsym(RTLD_DEFAULT, "glGetString");
    Dl_info info{};
    if (!symbol || !dladdr(symbol, &info) || !info.dli_fname) return "unknown";
    return info.dli_fname;
}

bool osmesaLoaded()
{
    std::ifstream maps("/proc/self/maps");
    std::string line;
    while (std::getline(maps, line))
        if (line.find("libOSMesa") != std::string::npos) return true;
    return false;
}

} // namespace osgrt
