#ifndef OSGRT_PACK_OCTAHEDRALNORMAL_H
#define OSGRT_PACK_OCTAHEDRALNORMAL_H

#include <osg/Vec3f>

#include <cstdint>

namespace osgrt
{

/// A unit normal in 32 bits: the octahedral map (Meyer et al. 2010; Cigolle et al. 2014,
/// "A Survey of Efficient Representations for Independent Unit Vectors") of the normal, x in
/// the low and y in the high 16 bits, each a signed integer in
/// [-layout::octahedralNormalScale, +layout::octahedralNormalScale]. The one decoding is
/// described in shaders/scene_layout.glsl ("osgrt_trianglePositions", shared-vertex layout) and
/// written in GLSL there; decodeOctahedralNormal below is its C++ twin, used to pick the code.
///
/// Of the four codes around the mapped point, the one whose decoded normal is closest to `normal`
/// ("precise" rounding): at most about 0.0073 degrees off
/// (pack.shared_vertices_store_each_vertex_once) for 16 bits per coordinate. A zero (or non-finite)
/// `normal` gets layout::octahedralZeroNormal, which decodes to (0, 0, 0), so a shader that falls
/// back to the geometric normal for a zero interpolated normal still does.
std::uint32_t encodeOctahedralNormal(const osg::Vec3f& normal);

/// The unit normal of a code (exactly the shader's arithmetic, in float).
osg::Vec3f decodeOctahedralNormal(std::uint32_t code);

} // namespace osgrt

#endif
