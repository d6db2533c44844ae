#ifndef OSGRT_HEADLESS_GLINFO_H
#define OSGRT_HEADLESS_GLINFO_H

#include <osg/GL>

#include <iosfwd>
#include <string>

namespace osgrt
{

/** What the OpenGL implementation behind a context says about itself.*/
struct GLInfo
{
    std::string vendor;
    std::string renderer;
    std::string version;
    std::string glslVersion;
    GLint maxTextureBufferSize = 0;
};

/** Queries the context current in this thread (e.g. between GraphicsContext::makeCurrent() and
 * releaseContext() after realize). Strings GL does not return are left empty.*/
GLInfo queryCurrentGLInfo();

/** Writes one "prefix: NAME: value" line per field.*/
void printGLInfo(std::ostream& out, const std::string& prefix, const GLInfo& info);

} // namespace osgrt

#endif
