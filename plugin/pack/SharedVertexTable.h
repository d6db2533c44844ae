#ifndef OSGRT_PACK_SHAREDVERTEXTABLE_H
#define OSGRT_PACK_SHAREDVERTEXTABLE_H

#include "accel/BottomLevel.h"

#include <osg/Vec3f>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace osgrt
{

/// The shared-vertex layout's vertices (shaders/scene_layout.glsl, osgrt_trianglePositions):
/// per geometry, each distinct pair of stored position and encoded normal once. Vertices are not
/// shared across geometries, so a geometry's vertices stay in the frame its instances expect.
/// Texcoords and colours stay per triangle corner (their buffers are unchanged), so a vertex is
/// what the intersection and the shading normal read, nothing more.
struct SharedVertexTable
{
    /// Three per stored triangle, in packed order (geometry by geometry, BVH leaf order within
    /// one): the index of its vertex in `positions`.
    std::vector<std::uint32_t> corners;
    std::vector<osg::Vec3f> positions;
    /// The octahedral code of each vertex's normal (OctahedralNormal.h).
    std::vector<std::uint32_t> normals;
};

/// Shares the vertices of `bottom`'s stored triangles, geometry by geometry in order. Two
/// corners share a vertex when their float positions are bit for bit equal and their normals
/// encode to the same code: what the shader reads is then identical either way.
SharedVertexTable shareVertices(const BottomLevel& bottom);

} // namespace osgrt

#endif
