#include "OsgdbSceneInput.h"

#include "PipelineChecks.h"

#include <pack/TextureBufferLimit.h>

#include <osgDB/ReaderWriter>
#include <osgDB/Registry>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace osgrt_fuzz
{

void requireReaderWriter(const char* extension)
{
    if (osgDB::Registry::instance()->getReaderWriterForExtension(extension)) return;
    std::fprintf(stderr,
                 "no osgDB ReaderWriter for '%s': set OSG_LIBRARY_PATH to the OSG fork's lib "
                 "folder (build-fuzz/osgrt-env.sh does)\n",
                 extension);
    std::exit(1);
}

void readAndCollect(const char* extension, const std::uint8_t* data, std::size_t size)
{
    osgDB::ReaderWriter* reader =
        osgDB::Registry::instance()->getReaderWriterForExtension(extension);
    std::istringstream stream(std::string(reinterpret_cast<const char*>(data), size));
    osgDB::ReaderWriter::ReadResult result = reader->readNode(stream, nullptr);
    osg::ref_ptr<osg::Node> node = result.getNode();
    if (node) collectAndPack(*node, osgrt::CollectOptions(), osgrt::guaranteedMaxTextureBufferSize);
}

} // namespace osgrt_fuzz
