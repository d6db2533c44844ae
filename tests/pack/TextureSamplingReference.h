#ifndef OSGRT_TESTS_PACK_TEXTURESAMPLINGREFERENCE_H
#define OSGRT_TESTS_PACK_TEXTURESAMPLINGREFERENCE_H

// What GL returns when it samples level 0 of a 2-D texture, computed in double on the CPU from
// the OpenGL 4.6 compatibility specification (section 8.14 and table 8.20), for checking the
// GLSL sampleSceneTexture against. Independent of plugin/pack and of the GLSL.

#include <osg/GL>
#include <osg/Vec4d>

#include <functional>

namespace osgrt_test
{

struct SamplingParameters
{
    int width = 1;
    int height = 1;
    GLenum wrapS = GL_REPEAT;
    GLenum wrapT = GL_REPEAT;
    /// GL_NEAREST or GL_LINEAR (the magnification filter).
    GLenum filter = GL_LINEAR;
    osg::Vec4d border;
};

/// Texel (s, t), 0 <= s < width, 0 <= t < height, as normalised RGBA.
using TexelLookup = std::function<osg::Vec4d(int s, int t)>;

osg::Vec4d referenceSample(const SamplingParameters& parameters, const TexelLookup& texel, double u,
                           double v);

} // namespace osgrt_test

#endif
