// Collect and pack on whatever osgDB's .osgb reader (the fork's osgdb_osg, uninstrumented) makes
// of the fuzzer's bytes. A crash inside the reader itself is OSG's; fuzz/README.md records
// what this target found there.

#include "OsgdbSceneInput.h"
#include "PipelineChecks.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    osgrt_fuzz::silenceOsgNotify();
    osgrt_fuzz::requireReaderWriter("osgb");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    osgrt_fuzz::readAndCollect("osgb", data, size);
    return 0;
}
