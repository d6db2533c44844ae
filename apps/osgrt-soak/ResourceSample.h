#ifndef OSGRT_SOAK_RESOURCESAMPLE_H
#define OSGRT_SOAK_RESOURCESAMPLE_H

#include <osg/GraphicsContext>

#include <ostream>
#include <string>

namespace osgrt
{

/// What a long run watches for leaks, at one moment.
struct ResourceSample
{
    unsigned int frame = 0;
    /// Resident set size, from /proc/self/statm.
    long residentKiB = 0;

    /// OSG's own books for the context (osg::TextureObjectManager, osg::GLBufferObjectManager):
    /// objects in use, orphaned (released by their owner, kept for reuse or awaiting deletion),
    /// and bytes in the pool.
    unsigned int textureObjectsActive = 0;
    unsigned int textureObjectsOrphaned = 0;
    unsigned int texturePoolBytes = 0;
    unsigned int bufferObjectsActive = 0;
    unsigned int bufferObjectsOrphaned = 0;
    unsigned int bufferPoolBytes = 0;

    /// What the GL itself holds: names 1..liveNameProbeLimit for which glIsTexture, glIsBuffer,
    /// glIsList (OSG draws Geometry through display lists by default), glIsProgram and glIsShader
    /// answer true. Independent of OSG's books, so a GL object OSG
    /// forgot to delete (or never counted) shows here.
    unsigned int glTextures = 0;
    unsigned int glBuffers = 0;
    unsigned int glDisplayLists = 0;
    unsigned int glPrograms = 0;
    unsigned int glShaders = 0;
};

/// Mesa hands out the lowest free names, so live objects sit below this bound unless there are
/// thousands of them.
constexpr unsigned int liveNameProbeLimit = 4096;

/// Samples this process and `context`, which it makes current and releases again.
ResourceSample sampleResources(osg::GraphicsContext& context, unsigned int frame);

/// The GL object counts of a sample, for comparing two of them.
std::string glObjectCounts(const ResourceSample& sample);

/// One line per sample: "frame 1000: rss 123456 KiB, ...".
std::ostream& operator<<(std::ostream& out, const ResourceSample& sample);

} // namespace osgrt

#endif
