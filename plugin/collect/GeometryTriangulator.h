#ifndef OSGRT_COLLECT_GEOMETRYTRIANGULATOR_H
#define OSGRT_COLLECT_GEOMETRYTRIANGULATOR_H

#include "CollectedScene.h"

#include <osg/Geometry>
#include <osg/Matrixd>

namespace osgrt
{

enum class TriangulationResult
{
    Triangles,                 ///< at least one triangle was appended
    NoTriangles,               ///< readable, but points/lines only or every triangle dropped
    SkippedNoVertices,         ///< no vertex array, or an empty one
    SkippedUnreadableVertices, ///< the vertex array type holds no positions
    SkippedDeprecatedData,     ///< pre-3.0 bindings OSG 3.6 refuses to draw
};

/// Appends the world-space triangle soup of `geometry` to `drawable` (positions, normals, and
/// texCoords when `textured`, colors when bound), sets drawable.normalsGenerated and
/// drawable.worldBound, and counts every dropped triangle in `stats`. The geometry is only read.
///
/// Per triangle: indices past the vertex array are dropped (trianglesDroppedBadIndex); the
/// positions go to world space as p * M (OSG's row vectors); then classifyTriangle() drops
/// non-finite and degenerate ones (TriangleQuality.h).
///
/// Winding: positions wind counter-clockwise about the face's normal side. A mirroring M
/// (det < 0) reverses the world winding of the source order, so b and c are swapped there;
/// without that, a raytracer culling back faces by winding would lose mirrored objects.
///
/// Normals are taken in OSG's draw semantics: only an array bound BIND_PER_VERTEX,
/// BIND_PER_PRIMITIVE_SET or BIND_OVERALL is drawn (BIND_UNDEFINED and BIND_OFF are ignored by
/// Geometry::drawVertexArraysImplementation), so only those are used, expanded per vertex. They
/// go through the normal matrix N = (M^-1)^T restricted to 3x3, which keeps n perpendicular to
/// every transformed tangent: with tangents t' = t * M, n' = n * (M^-1)^T gives
/// n' . t' = n (M^-1)^T M^T t^T = n . t = 0; then they are renormalised. A zero or non-finite
/// normal is replaced by the face normal (stats.normalsRepaired).
///
/// NORMAL GENERATION: when the geometry has no drawn normal array, the normals are FLAT face
/// normals, normalize((b-a) x (c-a)) of the world triangle (after the winding fix above), the
/// same for the three vertices. Not smoothed, on purpose: flat normals are exact for the plane
/// the raytracer intersects, need no crease-angle guess (smoothing a box's corners would bend
/// its faces' shading), and osgviewer itself generates nothing. A user who wants smooth normals
/// runs osgUtil::SmoothingVisitor on their own geometry, which the collector never modifies.
TriangulationResult triangulateGeometry(const osg::Geometry& geometry, const osg::Matrixd& toWorld,
                                        bool textured, CollectedDrawable& drawable,
                                        CollectStats& stats);

} // namespace osgrt

#endif
