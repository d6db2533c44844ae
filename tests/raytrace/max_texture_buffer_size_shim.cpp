// LD_PRELOAD library that makes the context report a smaller GL_MAX_TEXTURE_BUFFER_SIZE:
// $OSGRT_FAKE_MAX_TEXTURE_BUFFER_SIZE texels. Every other query, and this one when the variable
// is unset, goes to the real glGetIntegerv.
//
// One definition catches every caller: libosg and osgrt-render call glGetIntegerv through the
// PLT, and osg::getGLExtensionFuncPtr, which the plugin's query uses, resolves names with
// dlsym(dlopen(0)), the global scope, where a preloaded library comes first. RTLD_NEXT then finds
// the real entry point in the library loaded after this one (libOSMesa, see headless/).

#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <dlfcn.h>

#include <cstdlib>

namespace
{

constexpr unsigned int maxTextureBufferSizeEnum = 0x8C2B; // GL_MAX_TEXTURE_BUFFER_SIZE

using GetIntegerv = void (*)(unsigned int, int*);

GetIntegerv realGetIntegerv()
{
    static const GetIntegerv real =
        reinterpret_cast<GetIntegerv>(dlsym(RTLD_NEXT, "glGetIntegerv"));
    return real;
}

} // namespace

extern "C" __attribute__((visibility("default"))) void glGetIntegerv(unsigned int name, int* values)
{
    if (GetIntegerv real = realGetIntegerv()) real(name, values);
    if (name != maxTextureBufferSizeEnum || !values) return;
    if (const char* fake = std::getenv("OSGRT_FAKE_MAX_TEXTURE_BUFFER_SIZE"))
        *values = std::atoi(fake);
}
