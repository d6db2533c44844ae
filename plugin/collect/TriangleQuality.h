#ifndef OSGRT_COLLECT_TRIANGLEQUALITY_H
#define OSGRT_COLLECT_TRIANGLEQUALITY_H

#include <osg/Vec3d>

namespace osgrt
{

enum class TriangleVerdict
{
    Accepted,
    NonFinite,  ///< a coordinate is NaN or infinite
    Degenerate, ///< repeated vertex, zero area or collinear
};

/// Relative flatness below which a triangle counts as degenerate: |(b-a) x (c-a)| <= epsilon *
/// L^2, with L the longest edge. Since |(b-a) x (c-a)| = L * h for the height h onto that edge,
/// the test reads h / L <= epsilon: the apex lies within epsilon edge-lengths of the line
/// through the other two vertices. epsilon = 2^-23 is the float32 machine epsilon; the later
/// stages upload positions as float32 (RGBA32F texels), and a triangle flatter than one float
/// ulp of its own size has no reliable plane there: its face normal and the n.x + d = 0 plane
/// the intersection test uses are rounding noise. The test is scale-free (a millimetre part and
/// a building are judged alike) and catches exact cases too: a repeated vertex or index gives a
/// zero cross product, and three coincident points give 0 <= 0.
constexpr double degenerateRelativeHeight = 1.0 / 8388608.0; // 2^-23

/// Classifies a world-space triangle. Non-finite is checked first, because NaN comparisons
/// would make any area test meaningless.
TriangleVerdict classifyTriangle(const osg::Vec3d& a, const osg::Vec3d& b, const osg::Vec3d& c);

} // namespace osgrt

#endif
