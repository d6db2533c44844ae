#ifndef OSGRT_ANCHOR_ANCHORRAYS_H
#define OSGRT_ANCHOR_ANCHORRAYS_H

#include <osg/Vec3d>

#include <cstdint>

namespace osgrt::anchor
{

/// A ray to trace, in world coordinates: hits are searched for 0 < t along the unit direction
/// (the plugin offsets its reflection origins off the surface instead of raising t_min).
struct AnchorRay
{
    osg::Vec3d origin;
    osg::Vec3d direction;
};

/// The closest triangle a ray meets, in the collector's numbering: drawable index into
/// CollectedScene::drawables and triangle index within it (vertices 3i..3i+2); -1 and t = -1
/// when nothing is hit.
struct AnchorHit
{
    std::int32_t drawable = -1;
    std::int32_t triangle = -1;
    double t = -1.0;

    bool hit() const { return drawable >= 0; }
};

/// Whether two tracers' answers for the same ray are the same first hit: both miss, both hit the
/// same triangle, or a tie — both hit at distances within `tieDistance`, as when a ray crosses
/// an edge or vertex shared by the two triangles (which one wins there is each tracer's own
/// rounding, not a wrong answer). `tieDistance` should be a small fraction of the scene's
/// size; AnchorTieDistance gives the one the project uses.
inline bool sameFirstHit(const AnchorHit& a, const AnchorHit& b, double tieDistance)
{
    if (!a.hit() || !b.hit()) return a.hit() == b.hit();
    if (a.drawable == b.drawable && a.triangle == b.triangle) return true;
    const double dt = a.t > b.t ? a.t - b.t : b.t - a.t;
    return dt <= tieDistance;
}

/// The tie distance for a scene of scale M (the largest |coordinate| about the centre of its
/// box, TraceScene::sceneScale): 2^-16 M, the plugin's own reflection-ray offset, which is well
/// above float rounding at that scale (2^-23 M) and far below any feature a scene is built of.
inline double anchorTieDistance(double sceneScale)
{
    return sceneScale / 65536.0;
}

} // namespace osgrt::anchor

#endif
