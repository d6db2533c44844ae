#include "ReferenceRenderer.h"

#include "PathSignature.h"
#include "RayCones.h"
#include "ReflectionTracer.h"
#include "SubPixelPattern.h"
#include "SurfacePoint.h"
#include "SurfaceShader.h"
#include "TraceScene.h"

namespace osgrt::reference
{

namespace
{

void setPixel(FloatImage& image, int x, int row, const osg::Vec4d& value)
{
    for (int c = 0; c < 4; ++c)
        image.at(x, row, c) = float(value[c]);
}

/// Everything one primary ray gives: the colour of docs/shading-model.md and the hits and rays
/// on its way that the diagnostic images show.
struct PixelSample
{
    osg::Vec4d colour;
    bool hit = false;
    SurfaceHit primaryHit;
    bool reflective = false;    ///< the primary hit's k > 0
    bool reflectionRay = false; ///< a reflection ray leaves (k > 0 and maxDepth >= 1)
    Ray reflectedRay;
    bool reflectionHit = false;
    SurfaceHit reflectedHit;
    osg::Vec4d reflection; ///< trace(reflected, 1) and k, what pass 2 writes
};

class SampleTracer
{
public:
    SampleTracer(const CollectedScene& scene, const ViewerCamera& camera,
                 const TraceScene& traceScene, const SurfaceShader& shader,
                 const ReflectionTracer& tracer)
        : _scene(scene), _camera(camera), _traceScene(traceScene), _shader(shader), _tracer(tracer)
    {
    }

    /// `conePixel`: lod=cones for this ray, the pixel whose cone the reflection carries (the
    /// centre ray only: sub-samples of --spp N point-sample, the ground truth is not filtered
    /// twice).
    PixelSample trace(const Ray& ray, const int* conePixel = nullptr) const
    {
        PixelSample sample;
        sample.colour = osg::Vec4d(_camera.clearColour());
        if (!_traceScene.closestHit(ray, 0.0, sample.primaryHit)) return sample;
        sample.hit = true;
        const SurfaceHit& hit = sample.primaryHit;

        const CollectedDrawable& drawable = _scene.drawables[hit.drawable];
        const SurfacePoint point = describeHit(drawable, hit, ray);
        const osg::Vec4d local = _shader.shade(
            hit.drawable, point, _shader.primaryViewerDirection(hit.drawable, ray.direction));
        const double k = drawable.reflectionCoefficient;
        sample.reflective = k > 0.0;
        if (!(k > 0.0 && _tracer.maxDepth() >= 1))
        {
            sample.colour = local;
            return sample;
        }

        sample.reflectionRay = true;
        sample.reflectedRay = _tracer.reflectedRay(point, ray);
        sample.reflectionHit =
            _traceScene.closestHit(sample.reflectedRay, 0.0, sample.reflectedHit);
        const osg::Vec3d reflected =
            conePixel ? _tracer.trace(sample.reflectedRay, 1,
                                      mirrorPixelCone(_camera, conePixel[0], conePixel[1], drawable,
                                                      hit, point, ray))
                      : _tracer.trace(sample.reflectedRay, 1);
        sample.reflection = osg::Vec4d(reflected.x(), reflected.y(), reflected.z(), k);
        const osg::Vec3d blended =
            osg::Vec3d(local.x(), local.y(), local.z()) * (1.0 - k) + reflected * k;
        sample.colour =
            osg::Vec4d(blended.x(), blended.y(), blended.z(), k * k + (1.0 - k) * local.w());
        return sample;
    }

private:
    const CollectedScene& _scene;
    const ViewerCamera& _camera;
    const TraceScene& _traceScene;
    const SurfaceShader& _shader;
    const ReflectionTracer& _tracer;
};

/// The diagnostic images of the pixel-centre sample.
void writeCentreSample(ReferenceImages& images, int x, int row, const PixelSample& sample)
{
    setPixel(images.colour, x, row, sample.colour);
    setPixel(images.reflectiveMask, x, row,
             sample.reflective ? osg::Vec4d(1.0, 1.0, 1.0, 1.0) : osg::Vec4d(0.0, 0.0, 0.0, 1.0));
    if (!sample.hit) return;
    images.firstHit.at(x, row, 0) = float(sample.primaryHit.drawable);
    images.firstHit.at(x, row, 1) = float(sample.primaryHit.triangle);
    images.firstHit.at(x, row, 2) = float(sample.primaryHit.t);
    if (!sample.reflectionRay) return;
    for (int c = 0; c < 3; ++c)
    {
        images.reflectionRay.at(x, row, c) = float(sample.reflectedRay.origin[c]);
        images.reflectionRay.at(x, row, 3 + c) = float(sample.reflectedRay.direction[c]);
    }
    if (sample.reflectionHit)
    {
        images.reflectionFirstHit.at(x, row, 0) = float(sample.reflectedHit.drawable);
        images.reflectionFirstHit.at(x, row, 1) = float(sample.reflectedHit.triangle);
        images.reflectionFirstHit.at(x, row, 2) = float(sample.reflectedHit.t);
    }
    setPixel(images.reflection, x, row, sample.reflection);
}

/// A path that makes its pixel interior when every sub-sample follows it: a reflective primary
/// hit whose first reflection ray meets a drawable.
bool isMirrorInteriorPath(const std::vector<int>& path, const CollectedScene& scene)
{
    return path.size() >= 2 && scene.drawables[std::size_t(path[0])].reflectionCoefficient > 0.0 &&
           path[1] >= 0;
}

} // namespace

ReferenceImages renderReference(const CollectedScene& scene, const ViewerCamera& camera,
                                int maxDepth, int samplesPerPixel, bool rayCones)
{
    const int width = camera.width(), height = camera.height();
    ReferenceImages images;
    images.colour = FloatImage(width, height, rgbaChannelNames());
    images.reflectiveMask = FloatImage(width, height, rgbaChannelNames());
    images.interiorMask = FloatImage(width, height, rgbaChannelNames());
    images.firstHit = FloatImage(width, height, {"drawable", "triangle", "t"}, -1.0f);
    images.reflection = FloatImage(width, height, rgbaChannelNames());
    images.reflectionFirstHit = FloatImage(width, height, {"drawable", "triangle", "t"}, -1.0f);
    images.reflectionRay = FloatImage(width, height, {"ox", "oy", "oz", "dx", "dy", "dz"});

    const TraceScene traceScene(scene);
    const SurfaceShader shader(scene, camera);
    const ReflectionTracer tracer(traceScene, shader, camera.clearColour(), maxDepth);
    const SampleTracer sampleTracer(scene, camera, traceScene, shader, tracer);
    const SubPixelPattern pattern(samplesPerPixel);
    images.warnings = shader.warnings();

    for (int row = 0; row < height; ++row)
        for (int x = 0; x < width; ++x)
        {
            // The diagnostic images describe the ray through the pixel centre, the one the
            // rasterizer and pass 2 see; with one sample per pixel it is also the colour.
            const int pixel[2] = {x, row};
            writeCentreSample(
                images, x, row,
                sampleTracer.trace(camera.primaryRay(x, row), rayCones ? pixel : nullptr));

            // The box filter: the mean of the stratified sub-samples, each traced exactly as the
            // centre sample is.
            osg::Vec4d sum;
            std::vector<int> firstPath;
            bool samePath = true;
            for (int s = 0; s < pattern.count(); ++s)
            {
                const osg::Vec2d offset = pattern.offset(x, row, s);
                const Ray ray = camera.primaryRayAt(x + offset.x(), row + offset.y());
                if (pattern.count() > 1) sum += sampleTracer.trace(ray).colour;
                std::vector<int> path = pathDrawables(traceScene, tracer, ray);
                if (s == 0)
                    firstPath = std::move(path);
                else if (path != firstPath)
                    samePath = false;
            }
            if (pattern.count() > 1) setPixel(images.colour, x, row, sum / pattern.count());
            const bool interior = samePath && isMirrorInteriorPath(firstPath, scene);
            setPixel(images.interiorMask, x, row,
                     interior ? osg::Vec4d(1.0, 1.0, 1.0, 1.0) : osg::Vec4d(0.0, 0.0, 0.0, 1.0));
        }
    return images;
}

} // namespace osgrt::reference
