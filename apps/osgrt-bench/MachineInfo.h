#ifndef OSGRT_BENCH_MACHINEINFO_H
#define OSGRT_BENCH_MACHINEINFO_H

#include <string>

namespace osgrt::bench
{

/// What a timing depends on besides the code: llvmpipe renders on the CPU's cores.
struct MachineInfo
{
    std::string cpuModel;        ///< /proc/cpuinfo's first "model name", or "unknown"
    unsigned int cores = 0;      ///< hardware threads (std::thread::hardware_concurrency)
    std::string llvmpipeThreads; ///< $LP_NUM_THREADS, empty when unset
};

MachineInfo queryMachineInfo();

} // namespace osgrt::bench

#endif
