#include "pack/TextureBufferLimit.h"

#include <climits>
#include <sstream>

namespace osgrt
{

bool checkTextureBufferLimit(const std::vector<TextureBufferRequirement>& requirements,
                             GLint maxTexels, std::string& error)
{
    if (maxTexels <= 0)
    {
        error = "GL_MAX_TEXTURE_BUFFER_SIZE of " + std::to_string(maxTexels) +
                " texels is not a usable limit";
        return false;
    }
    std::ostringstream problems;
    bool fits = true;
    for (const TextureBufferRequirement& requirement : requirements)
    {
        // Shaders address texels with GLSL's 32-bit int, and osg::Image sizes its data with an
        // unsigned int, so 4 GiB is the most one buffer's image can hold whatever GL allows.
        const std::size_t bytes = requirement.texels * requirement.bytesPerTexel;
        const bool overInt = requirement.texels > std::size_t(INT_MAX);
        const bool overImage = bytes > std::size_t(UINT_MAX);
        if (requirement.texels <= std::size_t(maxTexels) && !overInt && !overImage) continue;
        problems << (fits ? "" : "; ") << "buffer texture " << requirement.buffer << " ("
                 << requirement.contents << ") needs " << requirement.texels << " texels (" << bytes
                 << " bytes) but ";
        if (overInt)
            problems << "GLSL int texel indices end at " << INT_MAX;
        else if (requirement.texels > std::size_t(maxTexels))
            problems << "GL_MAX_TEXTURE_BUFFER_SIZE is " << maxTexels << " texels";
        else
            problems << "an osg::Image holds at most " << UINT_MAX << " bytes";
        fits = false;
    }
    if (!fits) error = problems.str();
    return fits;
}

} // namespace osgrt
