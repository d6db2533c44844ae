#include "headless/GLInfo.h"

#include <cstdio>
#include <ostream>

namespace osgrt
{

namespace
{

std::string glString(GLenum name)
{
    const GLubyte* value = glGetString(name);
    return value ? std::string(reinterpret_cast<const char*>(value)) : std::string();
}

} // namespace

GLInfo queryCurrentGLInfo()
{
    GLInfo info;
    info.vendor = glString(GL_VENDOR);
    info.renderer = glString(GL_RENDERER);
    info.version = glString(GL_VERSION);
    info.glslVersion = glString(GL_SHADING_LANGUAGE_VERSION);
    // Before GL 3.1 the query is GL_INVALID_ENUM, an error OSG's own checks would misattribute.
    int major = 0, minor = 0;
    if (std::sscanf(info.version.c_str(), "%d.%d", &major, &minor) == 2 &&
        (major > 3 || (major == 3 && minor >= 1)))
    {
        glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &info.maxTextureBufferSize);
    }
    return info;
}

void printGLInfo(std::ostream& out, const std::string& prefix, const GLInfo& info)
{
    out << prefix << ": GL_VENDOR: " << info.vendor << "\n"
        << prefix << ": GL_RENDERER: " << info.renderer << "\n"
        << prefix << ": GL_VERSION: " << info.version << "\n"
        << prefix << ": GL_SHADING_LANGUAGE_VERSION: " << info.glslVersion << "\n"
        << prefix << ": GL_MAX_TEXTURE_BUFFER_SIZE: " << info.maxTextureBufferSize << std::endl;
}

} // namespace osgrt
