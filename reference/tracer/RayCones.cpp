#include "RayCones.h"

#include <algorithm>
#include <cmath>

namespace osgrt::reference
{

namespace
{

/// Where `ray` meets the plane of the triangle a, b, c, and the triangle's interpolated unit
/// normal there (barycentric weights extrapolated outside it), turned by `side`.
void onTrianglePlane(const CollectedDrawable& drawable, std::size_t first, const Ray& ray,
                     double side, osg::Vec3d& position, osg::Vec3d& normal)
{
    const osg::Vec3d& a = drawable.positions[first];
    const osg::Vec3d e1 = drawable.positions[first + 1] - a;
    const osg::Vec3d e2 = drawable.positions[first + 2] - a;
    const osg::Vec3d n = e1 ^ e2;
    const double t = ((a - ray.origin) * n) / (ray.direction * n);
    position = ray.origin + ray.direction * t;
    const osg::Vec3d v = position - a;
    const double d00 = e1 * e1, d01 = e1 * e2, d11 = e2 * e2, d20 = v * e1, d21 = v * e2;
    const double denominator = d00 * d11 - d01 * d01;
    const double w1 = (d11 * d20 - d01 * d21) / denominator;
    const double w2 = (d00 * d21 - d01 * d20) / denominator;
    normal = drawable.normals[first] * (1.0 - w1 - w2) + drawable.normals[first + 1] * w1 +
             drawable.normals[first + 2] * w2;
    normal.normalize();
    normal *= side;
}

double log2Floor(double value)
{
    // As the GLSL: the smallest normal float stands in for 0.
    return std::log2(std::max(value, 1.17549435e-38));
}

} // namespace

RayCone mirrorPixelCone(const ViewerCamera& camera, int column, int row,
                        const CollectedDrawable& drawable, const SurfaceHit& hit,
                        const SurfacePoint& point, const Ray& ray)
{
    const std::size_t first = std::size_t(hit.triangle) * 3;
    const double side = point.frontFacing ? 1.0 : -1.0;
    osg::Vec3d position, normal;
    onTrianglePlane(drawable, first, ray, side, position, normal);

    double spread = 0.0, normalChange = 0.0, alignment = 0.0;
    for (const Ray& neighbour :
         {camera.primaryRay(column + 1, row), camera.primaryRay(column, row + 1)})
    {
        osg::Vec3d p, n;
        onTrianglePlane(drawable, first, neighbour, side, p, n);
        spread += 0.5 * (neighbour.direction - ray.direction).length();
        const osg::Vec3d dn = n - normal, dp = p - position;
        normalChange += dn * dn;
        alignment += dn * dp;
    }
    RayCone cone;
    cone.width = spread * (position - camera.eyePosition()).length();
    const double sign = alignment > 0.0 ? 1.0 : alignment < 0.0 ? -1.0 : 0.0;
    cone.spread = spread + (drawable.normalsGenerated ? 0.0 : 2.0 * std::sqrt(normalChange) * sign);
    return cone;
}

double coneTextureLod(const CollectedDrawable& drawable, std::uint32_t triangle,
                      const TextureSampler& sampler, const osg::Vec3d& direction,
                      const osg::Vec3d& geometricNormal, double width)
{
    const std::size_t first = std::size_t(triangle) * 3;
    const osg::Vec2d t0(drawable.texCoords[first]), t1(drawable.texCoords[first + 1]),
        t2(drawable.texCoords[first + 2]);
    const osg::Vec2d a = t1 - t0, b = t2 - t0;
    const double texelArea = double(sampler.width()) * double(sampler.height()) *
                             std::abs(a.x() * b.y() - b.x() * a.y());
    const osg::Vec3d& p0 = drawable.positions[first];
    const double worldArea =
        ((drawable.positions[first + 1] - p0) ^ (drawable.positions[first + 2] - p0)).length();
    const double cosine = std::abs(direction * geometricNormal);
    return 0.5 * (log2Floor(texelArea) - log2Floor(worldArea)) + log2Floor(std::abs(width)) -
           log2Floor(cosine);
}

double coneCurvatureSpread(const CollectedDrawable& drawable, std::uint32_t triangle,
                           const osg::Vec3d& direction, const SurfacePoint& point, double width)
{
    const std::size_t first = std::size_t(triangle) * 3;
    const double side = point.frontFacing ? 1.0 : -1.0;
    double k = 0.0;
    for (std::size_t i = 0; i < 3; ++i)
    {
        const std::size_t j = (i + 1) % 3;
        const osg::Vec3d edge = drawable.positions[first + j] - drawable.positions[first + i];
        const double length2 = edge * edge;
        if (length2 > 0.0)
            k += ((drawable.normals[first + j] - drawable.normals[first + i]) * side) * edge /
                 length2;
    }
    k /= 3.0;
    return 2.0 * k * std::abs(width) /
           std::max(std::abs(direction * point.geometricNormal), 1.0e-5);
}

} // namespace osgrt::reference
