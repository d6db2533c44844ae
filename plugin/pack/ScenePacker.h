#ifndef OSGRT_PACK_SCENEPACKER_H
#define OSGRT_PACK_SCENEPACKER_H

#include "collect/CollectedScene.h"
#include "pack/PackedScene.h"

#include <osg/GL>

#include <string>

namespace osgrt
{

/// Stage 3 of the pipeline: writes a CollectedScene into the buffer textures of
/// shaders/scene_layout.glsl (the layout is documented there, once).
///
/// Every drawable is packed, reflective or not, in the collected order, since any of them can
/// appear in a reflection. Materials are deduplicated (MaterialTable.h) and so are textures and
/// their texels (TextureTable.h); a texture that cannot be packed gets one sentence in
/// PackedScene::warnings, once per texture, which the caller reports with the file's name, and
/// its drawables are packed untextured (stats.texturesRejected).
/// Positions are rebased on the centre of the box around all vertices (PackedScene::origin).
///
/// `maxTextureBufferTexels` is GL_MAX_TEXTURE_BUFFER_SIZE of the context that will render
/// (graph/MaxTextureBufferSize.h reads it with the context current;
/// guaranteedMaxTextureBufferSize is safe anywhere), or INT_MAX where no context exists yet, as in
/// the pseudo-loader, which checks each PackedBuffer::requirement against the real context at pass
/// 2's first cull. Sizes are checked before anything is allocated: when a buffer would not fit,
/// packing fails, `error` names the buffer, the texels needed and the maximum, and `packed` is left
/// unchanged.
///
/// `triangleLayout` chooses what osgrt_trianglePositions holds (TriangleLayout.h): the shared
/// vertices (the default) or one copy of the vertices per triangle, both read by the barycentric,
/// geometric, Moller-Trumbore and watertight tests, or the Baldwin-Weber rows.
bool packScene(const CollectedScene& scene, GLint maxTextureBufferTexels, PackedScene& packed,
               std::string& error, TriangleLayout triangleLayout = TriangleLayout::SharedVertices);

} // namespace osgrt

#endif
