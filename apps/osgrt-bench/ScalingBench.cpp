#include "ScalingBench.h"

#include "Accuracy.h"
#include "GpuReflectionRays.h"
#include "ScalingAccelerations.h"
#include "TimedRender.h"

#include "ScalingScene.h"
#if OSGRT_BENCH_HAS_EMBREE
#include "EmbreeScene.h"
#include "EmbreeTracer.h"
#endif

#include "cli/SceneLoader.h"
#include "collect/SceneCollector.h"
#include "headless/GLErrorCounter.h"
#include "pack/ScenePacker.h"

#include <osg/BoundingBox>
#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/WriteFile>

#include <algorithm>
#include <iostream>

namespace osgrt::bench
{
namespace
{

const char* const program = "osgrt-bench";

// The plugin's own assumption (ReaderWriterRaytrace.cpp): packing happens before a context
// exists.
constexpr GLint packingTexelLimit = 1 << 27;

bool fail(const std::string& message)
{
    std::cerr << program << ": " << message << std::endl;
    return false;
}

std::vector<double> times(const RenderResult& render, bool reflectionPass)
{
    std::vector<double> values;
    for (const GpuFrameTime& time : render.gpuTimes)
        values.push_back(reflectionPass ? time.reflectionPassMs : time.frameMs);
    return values;
}

double sceneScale(const CollectedScene& scene)
{
    osg::BoundingBoxd box;
    for (const CollectedDrawable& drawable : scene.drawables)
        for (const osg::Vec3d& position : drawable.positions)
            box.expandBy(position);
    double scale = 0.0;
    if (box.valid())
        for (int axis = 0; axis < 3; ++axis)
            scale = std::max(scale, 0.5 * (box._max[axis] - box._min[axis]));
    return scale;
}

class ScalingRun
{
public:
    ScalingRun(const BenchOptions& options, BenchEnvironment& environment)
        : _options(options), _environment(environment)
    {
        _glErrors = installGLErrorCounter();
    }
    ~ScalingRun() { _glErrors->uninstall(); }

    bool measureSize(long requested, std::vector<ScalingRow>& rows)
    {
        const std::string file = osgDB::concatPaths(
            _options.scalingDir, "scaling-" + std::to_string(requested) + ".osgb");
        if (!osgDB::makeDirectory(_options.scalingDir))
            return fail("cannot create the folder '" + _options.scalingDir + "'");
        const int quads = scenes::scalingSceneQuadsPerTileSide(requested);
        if (!osgDB::writeNodeFile(*scenes::makeScalingScene(quads), file))
            return fail("cannot write the scaling scene '" + file + "'");

        const SceneLoadResult loaded = loadScene(file, "");
        if (loaded.status != SceneLoadStatus::Loaded) return fail(loaded.error);
        const CollectedScene collected = collectScene(*loaded.scene);
        PackedScene packed;
        std::string error;
        if (!packScene(collected, packingTexelLimit, packed, error))
            return fail("'" + file + "': " + error);

#if OSGRT_BENCH_HAS_EMBREE
        const anchor::EmbreeScene embree(collected);
        if (!embree.valid()) return fail("'" + file + "': " + embree.error());
        const double tieDistance = anchor::anchorTieDistance(sceneScale(collected));
#endif

        const std::vector<ScalingAcceleration> accels = scalingAccelerations();
        const std::size_t triangles = collected.triangleCount();

        bool ok = true;
        for (const ScalingAcceleration& accel : accels)
        {
            ScalingRow row;
            row.requestedTriangles = requested;
            row.triangles = collected.triangleCount();
            row.accel = accel.name;
            row.options = timedOptions(accel);
            row.reducedSize = reduced(accel, triangles);
            row.width = row.reducedSize ? _options.reducedWidth : _options.width;
            row.height = row.reducedSize ? _options.reducedHeight : _options.height;
            row.frames = _options.frames;

            _glErrors->reset();
            const RenderResult timed =
                render(file + ".raytrace", row.options, row.width, row.height, row.frames);
            if (!timed.ok)
            {
                ok = fail(timed.error);
                continue;
            }
            row.frameMs = spreadOf(times(timed, false));
            row.passMs = spreadOf(times(timed, true));
            row.glErrors = _glErrors->getCount();
            // This structure's own first reflection rays at its image size, and Embree on
            // them: the rays are the same whichever structure casts them, the first hits
            // should be too.
            GpuReflectionRays gpu;
            if (!readRays(file + ".raytrace", accel, row.width, row.height, gpu))
            {
                ok = false;
                continue;
            }
            row.reflectionRays = gpu.tracedRays;
            row.gpuRaysPerSecond = row.passMs.median > 0.0
                                       ? double(row.reflectionRays) / (row.passMs.median * 1e-3)
                                       : 0.0;
            row.packedBytesPerTriangle = accel.packedBytesPerTriangle(packed.stats);
            row.bvhBuildMs = accel.buildMilliseconds(packed.stats);
#if OSGRT_BENCH_HAS_EMBREE
            const anchor::AnchorTraceResult traced =
                anchor::traceFirstHits(embree, gpu.rays, 0, _options.embreeSeconds);
            row.embreeRays = gpu.rays.size();
            row.embreeThreads = traced.threads;
            row.embreeRaysPerSecond = traced.raysPerSecond;
            row.embreeBuildMs = embree.buildSeconds() * 1e3;
            row.firstHitAgreement = firstHitAgreement(traced.hits, gpu.hits, tieDistance);
#endif

            std::cout << program << ": scaling " << row.triangles << " triangles, " << row.accel
                      << (row.reducedSize ? " (reduced size)" : "") << " " << row.width << "x"
                      << row.height << ": frame " << row.frameMs.median << " ms, reflection pass "
                      << row.passMs.median << " ms, " << row.gpuRaysPerSecond / 1e6
                      << " M rays/s; ";
#if OSGRT_BENCH_HAS_EMBREE
            std::cout << "Embree " << row.embreeRaysPerSecond / 1e6 << " M rays/s on "
                      << row.embreeThreads << " threads (build " << row.embreeBuildMs
                      << " ms), first hits agree " << 100.0 * row.firstHitAgreement << " %"
                      << std::endl;
#else
            // A build without Embree (the device bundle's) leaves the anchor columns at 0.
            std::cout << "no Embree anchor in this build" << std::endl;
#endif
            rows.push_back(row);
            if (row.glErrors > 0)
                ok = fail("'" + file + "' " + row.accel + ": " + std::to_string(row.glErrors) +
                          " OpenGL error(s)");
        }
        return ok;
    }

private:
    bool reduced(const ScalingAcceleration& accel, std::size_t triangles) const
    {
        return accel.name == "spheres" && _options.reduceAbove > 0 &&
               long(triangles) > _options.reduceAbove;
    }

    std::string timedOptions(const ScalingAcceleration& accel) const
    {
        std::string options = "mode=shader-reflective";
        if (!accel.option.empty()) options += " " + accel.option;
        if (!_options.extraOptions.empty()) options += " " + _options.extraOptions;
        return options;
    }

    RenderResult render(const std::string& file, const std::string& readerOptions, int width,
                        int height, unsigned int frames)
    {
        const scenes::ScalingSceneCamera view;
        RenderRequest request;
        request.sceneFile = file;
        request.readerOptions = readerOptions;
        request.width = width;
        request.height = height;
        request.frames = frames;
        request.homeCamera = false;
        request.eye = view.eye;
        request.center = view.centre;
        request.up = view.up;
        RenderResult result = renderTimed(request);
        if (result.ok)
            _environment.noteRenderer(result.gl.vendor, result.gl.renderer, result.gl.version);
        return result;
    }

    bool readRays(const std::string& file, const ScalingAcceleration& accel, int width, int height,
                  GpuReflectionRays& rays)
    {
        const std::string options = timedOptions(accel);
        const RenderResult origin =
            render(file, options + " debug=reflection-origin", width, height, 1);
        const RenderResult direction =
            render(file, options + " debug=reflection-direction", width, height, 1);
        const RenderResult hits = render(file, options + " debug=first-hit", width, height, 1);
        for (const RenderResult* result : {&origin, &direction, &hits})
            if (!result->ok) return fail(result->error);
        std::string error;
        if (!readGpuReflectionRays(toFloatImage(*origin.image), toFloatImage(*direction.image),
                                   toFloatImage(*hits.image), rays, error))
            return fail("'" + file + "': " + error);
        return true;
    }

    const BenchOptions& _options;
    BenchEnvironment& _environment;
    osg::ref_ptr<GLErrorCounter> _glErrors;
};

} // namespace

bool runScaling(const BenchOptions& options, BenchEnvironment& environment,
                std::vector<ScalingRow>& rows)
{
    ScalingRun run(options, environment);
    bool ok = true;
    for (long size : options.scalingSizes)
        ok = run.measureSize(size, rows) && ok;
    return ok;
}

} // namespace osgrt::bench
