#ifndef OSGRT_PACK_BALDWINWEBERTRANSFORM_H
#define OSGRT_PACK_BALDWINWEBERTRANSFORM_H

#include <osg/Vec3d>
#include <osg/Vec4f>

namespace osgrt
{

/// The per-triangle data of intersectBaldwinWeber (shaders/intersection.glsl): the three rows
/// of the affine map M from world to triangle space, M p = (row[i].xyz . p + row[i].w)_i.
/// M sends a to (0, 0, 0), b to (1, 0, 0), c to (0, 1, 0) and the normal
/// n = (b - a) x (c - a) to (0, 0, 1), so for a point p of the triangle's plane M p = (s, t, 0)
/// with s, t the barycentric weights of b and c; row[2].xyz = n / |n|^2.
///
/// This is Baldwin & Weber's 12-float variant (JCGT 5(3), 2016) with n as the free vector. Its
/// 9-float variant takes a coordinate axis as the free vector instead, which fixes one column
/// and saves three floats, but the shader must then branch on which axis (per triangle) and
/// row 2 becomes n / n_k, which loses the sign of n: the facing would need storing apart. The
/// 12-float rows are a plain matrix product in the shader and give the oriented normal.
struct BaldwinWeberRows
{
    osg::Vec4f row[3];
};

/// The rows for triangle (a, b, c), computed in double and rounded to float once. Pass the
/// rebased positions (world - PackedScene::origin, in double) so that the rows act on the
/// shader's rebased rays. A degenerate triangle (n = 0) gives all-zero rows, which the shader
/// never hits (its plane step divides by row2 . d = 0 and rejects).
BaldwinWeberRows baldwinWeberRows(const osg::Vec3d& a, const osg::Vec3d& b, const osg::Vec3d& c);

} // namespace osgrt

#endif
