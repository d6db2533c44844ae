#include "PathSignature.h"

#include "SurfacePoint.h"

namespace osgrt::reference
{

std::vector<int> pathDrawables(const TraceScene& scene, const ReflectionTracer& tracer,
                               const Ray& primary)
{
    std::vector<int> path;
    Ray ray = primary;
    for (int depth = 0;; ++depth)
    {
        SurfaceHit hit;
        if (!scene.closestHit(ray, 0.0, hit))
        {
            if (depth > 0) path.push_back(-1);
            return path;
        }
        path.push_back(int(hit.drawable));
        const CollectedDrawable& drawable = scene.scene().drawables[hit.drawable];
        if (!(drawable.reflectionCoefficient > 0.0 && depth < tracer.maxDepth())) return path;
        ray = tracer.reflectedRay(describeHit(drawable, hit, ray), ray);
    }
}

} // namespace osgrt::reference
