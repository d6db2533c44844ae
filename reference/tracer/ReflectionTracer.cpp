#include "ReflectionTracer.h"

namespace osgrt::reference
{

ReflectionTracer::ReflectionTracer(const TraceScene& scene, const SurfaceShader& shader,
                                   const osg::Vec4& clearColour, int maxDepth)
    : _scene(scene), _shader(shader),
      _clearColour(clearColour.r(), clearColour.g(), clearColour.b()), _maxDepth(maxDepth),
      _offset(scene.sceneScale() * 0x1p-16)
{
}

Ray ReflectionTracer::reflectedRay(const SurfacePoint& point, const Ray& incoming) const
{
    const osg::Vec3d& d = incoming.direction;
    const osg::Vec3d facingGeometric =
        point.frontFacing ? point.geometricNormal : -point.geometricNormal;
    const osg::Vec3d facingShading = point.frontFacing ? point.shadingNormal : -point.shadingNormal;

    osg::Vec3d reflected = d - facingShading * (2.0 * (facingShading * d));
    if (reflected * facingGeometric <= 0.0)
        reflected = d - facingGeometric * (2.0 * (facingGeometric * d));
    reflected.normalize();

    Ray ray;
    ray.origin = point.position + facingGeometric * _offset;
    ray.direction = reflected;
    return ray;
}

osg::Vec3d ReflectionTracer::trace(const Ray& ray, int depth) const
{
    return trace(ray, depth, nullptr);
}

osg::Vec3d ReflectionTracer::trace(const Ray& ray, int depth, RayCone cone) const
{
    return trace(ray, depth, &cone);
}

osg::Vec3d ReflectionTracer::trace(const Ray& ray, int depth, RayCone* cone) const
{
    SurfaceHit hit;
    if (!_scene.closestHit(ray, 0.0, hit)) return _clearColour;

    const CollectedDrawable& drawable = _scene.scene().drawables[hit.drawable];
    SurfacePoint point = describeHit(drawable, hit, ray);
    if (cone)
    {
        cone->width += cone->spread * hit.t;
        const TextureSampler& sampler = _shader.sampler(hit.drawable);
        if (sampler.valid() && point.hasTexCoord)
            point.textureLod = coneTextureLod(drawable, hit.triangle, sampler, ray.direction,
                                              point.geometricNormal, cone->width);
    }
    const osg::Vec4d shaded = _shader.shade(hit.drawable, point, -ray.direction);
    const osg::Vec3d local(shaded.x(), shaded.y(), shaded.z());

    const double k = drawable.reflectionCoefficient;
    if (k > 0.0 && depth < _maxDepth)
    {
        if (cone)
            cone->spread +=
                coneCurvatureSpread(drawable, hit.triangle, ray.direction, point, cone->width);
        return local * (1.0 - k) + trace(reflectedRay(point, ray), depth + 1, cone) * k;
    }
    return local;
}

} // namespace osgrt::reference
