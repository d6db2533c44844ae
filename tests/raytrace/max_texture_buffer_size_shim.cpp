// LD_PRELOAD library that makes the context report smaller limits than it has:
//   OSGRT_FAKE_MAX_TEXTURE_BUFFER_SIZE=N   glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE) gives N
//   OSGRT_FAKE_EXTENSION=NAME               one more extension, NAME, in glGetStringi's list
//   OSGRT_FAKE_FREE_VIDEO_MEMORY_KIB=K      GL_NVX_gpu_memory_info's available memory and
//                                           GL_ATI_meminfo's free VBO memory read K KiB
// Every other query, and these when their variable is unset, goes to the real GL.
//
// One definition catches every caller: libosg and osgrt-render call glGetIntegerv through the
// PLT, and osg::getGLExtensionFuncPtr, which the plugin's queries and OSG's extension list use,
// resolves names with dlsym(dlopen(0)), the global scope, where a preloaded library comes first.
// RTLD_NEXT then finds the real entry points in the library loaded after this one (libOSMesa,
// see headless/).

#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <dlfcn.h>

#include <cstdlib>

namespace
{

constexpr unsigned int maxTextureBufferSizeEnum = 0x8C2B; // GL_MAX_TEXTURE_BUFFER_SIZE
constexpr unsigned int numExtensionsEnum = 0x821D;        // GL_NUM_EXTENSIONS
constexpr unsigned int extensionsEnum = 0x1F03;           // GL_EXTENSIONS
constexpr unsigned int availableMemoryNVX = 0x9049;       // GL_NVX_gpu_memory_info
constexpr unsigned int vboFreeMemoryATI = 0x87FB;         // GL_ATI_meminfo

using GetIntegerv = void (*)(unsigned int, int*);
using GetStringi = const unsigned char* (*)(unsigned int, unsigned int);

GetIntegerv realGetIntegerv()
{
    static const GetIntegerv real =
        reinterpret_cast<GetIntegerv>(dlsym(RTLD_NEXT, "glGetIntegerv"));
    return real;
}

GetStringi realGetStringi()
{
    static const GetStringi real = reinterpret_cast<GetStringi>(dlsym(RTLD_NEXT, "glGetStringi"));
    return real;
}

int realExtensionCount()
{
    int count = 0;
    if (GetIntegerv real = realGetIntegerv()) real(numExtensionsEnum, &count);
    return count;
}

} // namespace

extern "C" __attribute__((visibility("default"))) void glGetIntegerv(unsigned int name, int* values)
{
    const char* freeMemory = std::getenv("OSGRT_FAKE_FREE_VIDEO_MEMORY_KIB");
    if (freeMemory && values && (name == availableMemoryNVX || name == vboFreeMemoryATI))
    {
        // Not passed on: the real GL has neither extension and would record GL_INVALID_ENUM.
        const int kib = std::atoi(freeMemory);
        values[0] = kib;
        if (name == vboFreeMemoryATI) values[1] = values[2] = values[3] = kib;
        return;
    }
    if (GetIntegerv real = realGetIntegerv()) real(name, values);
    if (!values) return;
    if (name == maxTextureBufferSizeEnum)
    {
        if (const char* fake = std::getenv("OSGRT_FAKE_MAX_TEXTURE_BUFFER_SIZE"))
            *values = std::atoi(fake);
    }
    else if (name == numExtensionsEnum && std::getenv("OSGRT_FAKE_EXTENSION"))
        *values += 1;
}

extern "C" __attribute__((visibility("default"))) const unsigned char*
glGetStringi(unsigned int name, unsigned int index)
{
    const char* fake = std::getenv("OSGRT_FAKE_EXTENSION");
    if (fake && name == extensionsEnum && int(index) == realExtensionCount())
        return reinterpret_cast<const unsigned char*>(fake);
    GetStringi real = realGetStringi();
    return real ? real(name, index) : nullptr;
}
