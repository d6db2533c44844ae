#ifndef OSGRT_SHADERSOURCE_EMBEDDEDSHADER_H
#define OSGRT_SHADERSOURCE_EMBEDDEDSHADER_H

#include <string>
#include <vector>

namespace osgrt
{

/// One shader file compiled into the library by osgrt_embed_shaders (EmbedShaders.cmake).
struct EmbeddedShader
{
    /// The file's base name, e.g. "scene_layout.glsl".
    std::string name;
    /// Its exact bytes.
    std::string text;
};

/// Every file of the repository's shaders/ folder, as it was at build time.
const std::vector<EmbeddedShader>& embeddedShaders();

} // namespace osgrt

#endif
