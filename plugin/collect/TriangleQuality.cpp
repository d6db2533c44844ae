#include "TriangleQuality.h"

#include <algorithm>
#include <cmath>

namespace osgrt
{

namespace
{

bool isFinite(const osg::Vec3d& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

} // namespace

TriangleVerdict classifyTriangle(const osg::Vec3d& a, const osg::Vec3d& b, const osg::Vec3d& c)
{
    if (!isFinite(a) || !isFinite(b) || !isFinite(c)) return TriangleVerdict::NonFinite;

    const osg::Vec3d ab = b - a, bc = c - b, ca = a - c;
    const double longestSquared = std::max({ab.length2(), bc.length2(), ca.length2()});
    const double twiceArea = (ab ^ (c - a)).length();
    // The cross product of huge coordinates can overflow to infinity even though the inputs are
    // finite; such a triangle cannot be uploaded as float32 either.
    if (!std::isfinite(twiceArea) || !std::isfinite(longestSquared))
        return TriangleVerdict::NonFinite;
    if (twiceArea <= degenerateRelativeHeight * longestSquared) return TriangleVerdict::Degenerate;
    return TriangleVerdict::Accepted;
}

} // namespace osgrt
