#ifndef OSGRT_PACK_TRIANGLELAYOUT_H
#define OSGRT_PACK_TRIANGLELAYOUT_H

#include "pack/SceneLayout.h"

namespace osgrt
{

/// What osgrt_trianglePositions holds per triangle (shaders/scene_layout.glsl): the three
/// rebased vertices, which the vertex-based ray/triangle tests read, or intersectBaldwinWeber's
/// precomputed rows. Chosen at packing time; the shader reads it from a uniform.
enum class TriangleLayout
{
    Vertices,        ///< 3 slots: the vertices, w of the first = drawable index
    BaldwinWeberRows ///< 4 slots: the rows of BaldwinWeberTransform.h, then the drawable index
};

inline int positionSlotsPerTriangle(TriangleLayout layout)
{
    return layout == TriangleLayout::BaldwinWeberRows ? layout::baldwinWeberSlotsPerTriangle
                                                      : layout::slotsPerTriangle;
}

/// The value of the osgrt_triangleLayout uniform.
inline int triangleLayoutUniformValue(TriangleLayout layout)
{
    return layout == TriangleLayout::BaldwinWeberRows ? layout::triangleLayout::baldwinWeberRows
                                                      : layout::triangleLayout::vertices;
}

} // namespace osgrt

#endif
