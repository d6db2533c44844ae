#include "MachineInfo.h"

#include <cstdlib>
#include <fstream>
#include <thread>

namespace osgrt::bench
{

MachineInfo queryMachineInfo()
{
    MachineInfo info;
    info.cpuModel = "unknown";
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line;
    while (std::getline(cpuinfo, line))
    {
        if (line.compare(0, 10, "model name") != 0) continue;
        const std::string::size_type colon = line.find(':');
        if (colon != std::string::npos && colon + 2 <= line.size())
            info.cpuModel = line.substr(colon + 2);
        break;
    }
    info.cores = std::thread::hardware_concurrency();
    if (const char* threads = std::getenv("LP_NUM_THREADS")) info.llvmpipeThreads = threads;
    return info;
}

} // namespace osgrt::bench
