// Stages 1 and 2 (collect, pack) on scene graphs built directly from the fuzzer's bytes
// (FuzzedSceneGraph.h): the project's own code against the worst a model file can hold,
// without an OSG reader between the bytes and the graph. Invariants: PipelineChecks.h.

#include "FuzzInput.h"
#include "FuzzedSceneGraph.h"
#include "PipelineChecks.h"

#include <pack/TextureBufferLimit.h>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    osgrt_fuzz::silenceOsgNotify();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    osgrt_fuzz::FuzzInput in(data, size);
    const osgrt::CollectOptions options = osgrt_fuzz::fuzzedCollectOptions(in);
    // The GL minimum, a typical driver's limit, or one so small that most scenes are refused.
    const GLint maxTexels = in.pick<GLint>({osgrt::guaranteedMaxTextureBufferSize, 1 << 27, 4});
    osg::ref_ptr<osg::Node> root = osgrt_fuzz::buildFuzzedSceneGraph(in);
    osgrt_fuzz::collectAndPack(*root, options, maxTexels);
    return 0;
}
