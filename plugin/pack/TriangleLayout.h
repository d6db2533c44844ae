#ifndef OSGRT_PACK_TRIANGLELAYOUT_H
#define OSGRT_PACK_TRIANGLELAYOUT_H

#include "pack/SceneLayout.h"

namespace osgrt
{

/// What osgrt_trianglePositions (and osgrt_triangleNormals) hold per triangle
/// (shaders/scene_layout.glsl). Chosen at packing time; the shader reads it from a uniform, and
/// its hot path (the vertices of a triangle under test) from the define that
/// RaytraceGraph sets for the vertex layout.
enum class TriangleLayout
{
    /// 3 slots: the vertices, w = drawable and source indices; 3 float normals in
    /// osgrt_triangleNormals. 96 bytes per triangle.
    Vertices,
    /// 4 slots: the rows of BaldwinWeberTransform.h, then the indices; float normals as above.
    BaldwinWeberRows,
    /// 1 slot naming 3 vertex slots, and each geometry's distinct vertices once, position and
    /// octahedral normal in 1 slot: 16 bytes per triangle plus 16 per vertex.
    SharedVertices
};

/// The layout the vertex-based tests read unless `sharedVerticesDisabled`, or the rows for the
/// method that reads them.
inline TriangleLayout triangleLayoutFor(bool methodReadsRows, bool sharedVerticesDisabled)
{
    if (methodReadsRows) return TriangleLayout::BaldwinWeberRows;
    return sharedVerticesDisabled ? TriangleLayout::Vertices : TriangleLayout::SharedVertices;
}

/// Slots of osgrt_trianglePositions per triangle, before the shared layout's vertex slots.
inline int positionSlotsPerTriangle(TriangleLayout layout)
{
    switch (layout)
    {
    case TriangleLayout::BaldwinWeberRows:
        return layout::baldwinWeberSlotsPerTriangle;
    case TriangleLayout::SharedVertices:
        return layout::sharedVertexSlotsPerTriangle;
    case TriangleLayout::Vertices:
        break;
    }
    return layout::slotsPerTriangle;
}

/// True for the layouts that keep float normals in osgrt_triangleNormals.
inline bool hasNormalBuffer(TriangleLayout layout)
{
    return layout != TriangleLayout::SharedVertices;
}

/// The value of the osgrt_triangleLayout uniform.
inline int triangleLayoutUniformValue(TriangleLayout layout)
{
    switch (layout)
    {
    case TriangleLayout::BaldwinWeberRows:
        return layout::triangleLayout::baldwinWeberRows;
    case TriangleLayout::SharedVertices:
        return layout::triangleLayout::sharedVertices;
    case TriangleLayout::Vertices:
        break;
    }
    return layout::triangleLayout::vertices;
}

} // namespace osgrt

#endif
