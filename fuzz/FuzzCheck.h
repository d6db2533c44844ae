#ifndef OSGRT_FUZZ_FUZZCHECK_H
#define OSGRT_FUZZ_FUZZCHECK_H

// Property checks inside fuzz targets: a violated property aborts, which libFuzzer (and the
// corpus replayer) report as a crash with the input that caused it.

#include <cstdio>
#include <cstdlib>
#include <string>

namespace osgrt_fuzz
{

inline void require(bool holds, const std::string& property)
{
    if (holds) return;
    std::fprintf(stderr, "fuzz property violated: %s\n", property.c_str());
    std::abort();
}

} // namespace osgrt_fuzz

#endif
