// glIsBuffer, glIsProgram and glIsShader are GL 1.5/2.0 entry points: their prototypes come from
// glext.h, and libOSMesa, loaded first (headless/CMakeLists.txt), defines them.
#define GL_GLEXT_PROTOTYPES
#include "ResourceSample.h"

#include <osg/BufferObject>
#include <osg/ContextData>
#include <osg/GL>
#include <osg/State>
#include <osg/Texture>

#include <fstream>
#include <sstream>
#include <unistd.h>

namespace osgrt
{
namespace
{

long residentKiB()
{
    std::ifstream statm("/proc/self/statm");
    long sizePages = 0, residentPages = 0;
    if (!(statm >> sizePages >> residentPages)) return -1;
    return residentPages * (sysconf(_SC_PAGESIZE) / 1024);
}

template <typename IsObject> unsigned int liveNames(IsObject isObject)
{
    unsigned int count = 0;
    for (GLuint name = 1; name <= liveNameProbeLimit; ++name)
        if (isObject(name)) ++count;
    return count;
}

} // namespace

ResourceSample sampleResources(osg::GraphicsContext& context, unsigned int frame)
{
    ResourceSample sample;
    sample.frame = frame;
    sample.residentKiB = residentKiB();

    const unsigned int contextID = context.getState()->getContextID();
    osg::TextureObjectManager* textures = osg::get<osg::TextureObjectManager>(contextID);
    sample.textureObjectsActive = textures->getNumberActiveTextureObjects();
    sample.textureObjectsOrphaned = textures->getNumberOrphanedTextureObjects();
    sample.texturePoolBytes = textures->getCurrTexturePoolSize();
    osg::GLBufferObjectManager* buffers = osg::get<osg::GLBufferObjectManager>(contextID);
    sample.bufferObjectsActive = buffers->getNumberActiveGLBufferObjects();
    sample.bufferObjectsOrphaned = buffers->getNumberOrphanedGLBufferObjects();
    sample.bufferPoolBytes = buffers->getCurrGLBufferObjectPoolSize();

    if (context.makeCurrent())
    {
        sample.glTextures = liveNames([](GLuint name) { return glIsTexture(name) == GL_TRUE; });
        sample.glBuffers = liveNames([](GLuint name) { return glIsBuffer(name) == GL_TRUE; });
        sample.glDisplayLists = liveNames([](GLuint name) { return glIsList(name) == GL_TRUE; });
        sample.glPrograms = liveNames([](GLuint name) { return glIsProgram(name) == GL_TRUE; });
        sample.glShaders = liveNames([](GLuint name) { return glIsShader(name) == GL_TRUE; });
        context.releaseContext();
    }
    return sample;
}

std::string glObjectCounts(const ResourceSample& sample)
{
    std::ostringstream out;
    out << "OSG textures " << sample.textureObjectsActive << " active + "
        << sample.textureObjectsOrphaned << " orphaned (" << sample.texturePoolBytes
        << " B), OSG buffers " << sample.bufferObjectsActive << " active + "
        << sample.bufferObjectsOrphaned << " orphaned (" << sample.bufferPoolBytes
        << " B), GL names: " << sample.glTextures << " textures, " << sample.glBuffers
        << " buffers, " << sample.glDisplayLists << " display lists, " << sample.glPrograms
        << " programs, " << sample.glShaders << " shaders";
    return out.str();
}

std::ostream& operator<<(std::ostream& out, const ResourceSample& sample)
{
    return out << "frame " << sample.frame << ": rss " << sample.residentKiB << " KiB, "
               << glObjectCounts(sample);
}

} // namespace osgrt
