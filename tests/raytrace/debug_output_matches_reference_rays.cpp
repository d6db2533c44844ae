// The plugin's debug= outputs against the CPU reference tracer, ray by ray: for every pixel where
// both the GPU and the reference cast a reflection ray, debug=first-hit must name the same
// drawable (>= 99% of the pixels) and, where it names the same triangle, the same t;
// debug=reflection-origin and debug=reflection-direction must give the reference's ray; alpha
// must count between 1 and depth rays; and no GL error may occur.
//
// Measured on llvmpipe at 160x120, depth 4: default.osgt (home view) 824 mirror pixels, all
// drawables and 823 triangles agree (the other on the diagonal of a split quad), t relative
// error median 2.2e-5, largest 1.2e-3 (grazing); facing-mirrors.osgt (between the mirrors)
// 17092 mirror pixels, all agree, t median 2.3e-6, largest 5.9e-6. Directions agree to 1e-5,
// origins to 8e-6 of the scene size; no pixel is a mirror for one side only.
//
// usage: debug_output_matches_reference_rays SCENE.osgt [ex,ey,ez,cx,cy,cz,ux,uy,uz]

#include "Accuracy.h"
#include "TimedRender.h"

#include "cli/CommandLineValues.h"
#include "collect/SceneCollector.h"
#include "headless/GLErrorCounter.h"
#include "tracer/ReferenceRenderer.h"
#include "tracer/ViewerCamera.h"

#include <osgDB/ReadFile>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{

using osgrt::reference::FloatImage;

constexpr int width = 160;
constexpr int height = 120;
constexpr int depth = 4;

constexpr double minDrawableAgreement = 0.99;
constexpr double minTriangleAgreement = 0.98;
/// Pixels only one side rasterizes as mirror (silhouettes), as a fraction of the mirror pixels.
constexpr double maxCoverageMismatch = 0.01;
constexpr double maxMedianTRelativeError = 2e-4;
/// The 99th percentile: at grazing incidence on the surface hit, a direction error of 1e-5
/// changes t without bound.
constexpr double maxTRelativeErrorP99 = 1e-2;
constexpr double maxDirectionError = 1e-4;
/// Origins, relative to the scene's size (the largest |coordinate|).
constexpr double maxOriginError = 1e-4;

int failures = 0;

void check(bool condition, const std::string& what)
{
    std::cout << (condition ? "ok:   " : "FAIL: ") << what << std::endl;
    if (!condition) ++failures;
}

double percentile(std::vector<double> values, double fraction)
{
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t rank = std::size_t(std::ceil(fraction * double(values.size())));
    return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

bool renderDebug(const std::string& scene, const osgrt::reference::CameraRequest& camera,
                 const std::string& output, FloatImage& image)
{
    osgrt::bench::RenderRequest request;
    request.homeCamera = camera.home;
    request.eye = camera.eye;
    request.center = camera.center;
    request.up = camera.up;
    request.sceneFile = scene + ".raytrace";
    request.readerOptions = "depth=" + std::to_string(depth) + " debug=" + output;
    request.width = width;
    request.height = height;
    request.frames = 1;
    const osgrt::bench::RenderResult result = osgrt::bench::renderTimed(request);
    if (!result.ok)
    {
        std::cerr << "cannot render " << request.sceneFile << " " << request.readerOptions << ": "
                  << result.error << std::endl;
        return false;
    }
    image = osgrt::bench::toFloatImage(*result.image);
    return true;
}

double sceneSize(const osgrt::CollectedScene& scene)
{
    double size = 0.0;
    for (const osgrt::CollectedDrawable& drawable : scene.drawables)
        for (const osg::Vec3d& vertex : drawable.positions)
            for (int c = 0; c < 3; ++c)
                size = std::max(size, std::abs(vertex[c]));
    return size;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2)
    {
        std::cerr << "usage: debug_output_matches_reference_rays SCENE.osgt "
                     "[ex,ey,ez,cx,cy,cz,ux,uy,uz]"
                  << std::endl;
        return 2;
    }
    const std::string scene = argv[1];
    osgrt::reference::CameraRequest request;
    request.width = width;
    request.height = height;
    std::string error;
    if (argc > 2)
    {
        request.home = false;
        if (!osgrt::cli::parseCameraVectors(argv[2], request.eye, request.center, request.up,
                                            error))
        {
            std::cerr << error << std::endl;
            return 2;
        }
    }

    osg::ref_ptr<osg::Node> model = osgDB::readRefNodeFile(scene);
    if (!model)
    {
        std::cerr << "cannot read " << scene << std::endl;
        return 1;
    }
    const osgrt::CollectedScene collected = osgrt::collectScene(*model, osgrt::CollectOptions());
    osgrt::reference::ViewerCamera camera;
    if (!osgrt::reference::ViewerCamera::create(*model, request, camera, error))
    {
        std::cerr << error << std::endl;
        return 1;
    }
    const osgrt::reference::ReferenceImages reference =
        osgrt::reference::renderReference(collected, camera, depth);

    osg::ref_ptr<osgrt::GLErrorCounter> glErrors = osgrt::installGLErrorCounter();
    FloatImage hits, origins, directions;
    if (!renderDebug(scene, request, "first-hit", hits) ||
        !renderDebug(scene, request, "reflection-origin", origins) ||
        !renderDebug(scene, request, "reflection-direction", directions))
        return 1;
    const unsigned int errorCount = glErrors->getCount();
    glErrors->uninstall();

    std::size_t mirror = 0, mismatch = 0, sameDrawable = 0, sameTriangle = 0, badRayCount = 0;
    std::size_t bouncing = 0, wrongBounce = 0;
    std::vector<double> tErrors, directionErrors, originErrors;
    const double size = sceneSize(collected);
    for (int row = 0; row < height; ++row)
        for (int x = 0; x < width; ++x)
        {
            const bool gpu = hits.at(x, row, 3) < 0.0f;
            const bool ref = reference.reflectiveMask.at(x, row, 0) > 0.5f;
            if (gpu != ref) ++mismatch;
            if (!gpu || !ref) continue;
            ++mirror;
            const float rays = -hits.at(x, row, 3);
            if (rays < 1.0f || rays > float(depth) || rays != std::floor(rays) ||
                origins.at(x, row, 3) != hits.at(x, row, 3) ||
                directions.at(x, row, 3) != hits.at(x, row, 3))
                ++badRayCount;
            const FloatImage& expected = reference.reflectionFirstHit;
            if (hits.at(x, row, 0) != expected.at(x, row, 0)) continue;
            ++sameDrawable;
            // The count past the first ray: a second one exactly where the first ray's hit
            // reflects (depth >= 2), none where it misses or hits a non-reflective surface.
            const int hitDrawable = int(expected.at(x, row, 0));
            const bool bounces =
                hitDrawable >= 0 && collected.drawables[hitDrawable].reflectionCoefficient > 0.0f;
            bouncing += bounces ? 1 : 0;
            if (bounces != (rays >= 2.0f)) ++wrongBounce;
            if (hits.at(x, row, 1) != expected.at(x, row, 1)) continue;
            ++sameTriangle;
            if (expected.at(x, row, 2) > 0.0f)
                tErrors.push_back(std::abs(hits.at(x, row, 2) - expected.at(x, row, 2)) /
                                  expected.at(x, row, 2));
            double direction = 0.0, origin = 0.0;
            for (int c = 0; c < 3; ++c)
            {
                direction = std::max(direction,
                                     double(std::abs(directions.at(x, row, c) -
                                                     reference.reflectionRay.at(x, row, 3 + c))));
                origin = std::max(origin, double(std::abs(origins.at(x, row, c) -
                                                          reference.reflectionRay.at(x, row, c))));
            }
            directionErrors.push_back(direction);
            originErrors.push_back(origin / size);
        }

    std::cout << scene << ": " << mirror << " mirror pixels in both, " << mismatch
              << " in one only; same drawable " << sameDrawable << ", same triangle "
              << sameTriangle << "; t relative error median " << percentile(tErrors, 0.5) << " max "
              << percentile(tErrors, 1.0) << "; direction error max "
              << percentile(directionErrors, 1.0) << "; origin error max "
              << percentile(originErrors, 1.0) << "; GL errors " << errorCount << std::endl;
    check(errorCount == 0, "no GL error");
    check(mirror > std::size_t(width * height / 50), "the mirrors cover over 2% of the image");
    check(double(mismatch) <= maxCoverageMismatch * double(mirror),
          "GPU and reference rasterize the same mirror pixels");
    check(badRayCount == 0, "alpha counts 1..depth rays in all three outputs");
    check(wrongBounce == 0, "a second ray exactly where the first hit reflects (" +
                                std::to_string(bouncing) + " pixels)");
    check(double(sameDrawable) >= minDrawableAgreement * double(mirror),
          "first-hit drawables agree for >= 99% of the mirror pixels");
    check(double(sameTriangle) >= minTriangleAgreement * double(mirror),
          "first-hit triangles agree for >= 98% of the mirror pixels");
    check(percentile(tErrors, 0.5) <= maxMedianTRelativeError, "median t relative error");
    check(percentile(tErrors, 0.99) <= maxTRelativeErrorP99, "99th percentile t relative error");
    check(percentile(directionErrors, 1.0) <= maxDirectionError, "reflection directions");
    check(percentile(originErrors, 1.0) <= maxOriginError, "reflection origins");
    return failures == 0 ? 0 : 1;
}
