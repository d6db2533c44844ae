// Collect and pack on whatever osgDB's .osg reader (the deprecated text format: the fork's
// osgdb_osg with the osgdb_deprecated_osg wrappers) makes of the fuzzer's bytes. A crash
// inside the reader itself is OSG's; fuzz/README.md records what the campaign found there.

#include "OsgdbSceneInput.h"
#include "PipelineChecks.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    osgrt_fuzz::silenceOsgNotify();
    osgrt_fuzz::requireReaderWriter("osg");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    osgrt_fuzz::readAndCollect("osg", data, size);
    return 0;
}
