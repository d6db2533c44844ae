#include "ScalingBench.h"

#include "Accuracy.h"
#include "GpuReflectionRays.h"
#include "PixelTilePackets.h"
#include "ScalingAccelerations.h"
#include "ScalingRepeats.h"
#include "TimedRender.h"

#include "ScalingScene.h"
#if OSGRT_BENCH_HAS_EMBREE
#include "EmbreePacketTracer.h"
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
#include <map>
#include <sstream>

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

#if OSGRT_BENCH_HAS_EMBREE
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
#endif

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
        // Packed in each triangle layout a row renders with, for its bytes and build time.
        std::map<TriangleLayout, PackedScene> packings;
        std::string error;
        for (const ScalingAcceleration& accel : scalingAccelerations())
            if (packings.count(accel.triangleLayout) == 0 &&
                !packScene(collected, packingTexelLimit, packings[accel.triangleLayout], error,
                           accel.triangleLayout))
                return fail("'" + file + "': " + error);

#if OSGRT_BENCH_HAS_EMBREE
        const anchor::EmbreeScene embree(collected);
        if (!embree.valid()) return fail("'" + file + "': " + embree.error());
        const double tieDistance = anchor::anchorTieDistance(sceneScale(collected));
#endif

        // One entry per structure, measured in --repeat rounds: every structure's timed render,
        // then Embree on every structure's rays, so that a drift in the machine's load hits
        // the GPU and Embree of one round alike.
        std::vector<Measured> measured;
        for (const ScalingAcceleration& accel : scalingAccelerations())
        {
            measured.emplace_back();
            measured.back().accel = accel;
            measured.back().row = configuredRow(requested, collected.triangleCount(), accel);
        }
        bool ok = true;
        for (Measured& m : measured)
        {
            const PackStats& stats = packings[m.accel.triangleLayout].stats;
            m.row.packedBytesPerTriangle = m.accel.packedBytesPerTriangle(stats);
            m.row.bvhBuildMs = m.accel.buildMilliseconds(stats);
            // This structure's own first reflection rays at its image size, once: the rays
            // are the same whichever structure casts them, the first hits should be too.
            m.ok = readRays(file + ".raytrace", m.accel, m.row.width, m.row.height, m.gpu) &&
                   readWork(file + ".raytrace", m.accel, m.row.width, m.row.height, m.row.work);
            m.row.reflectionRays = m.gpu.tracedRays;
            m.packets = pixelTilePackets(m.gpu.pixels);
            ok = ok && m.ok;
        }
        for (unsigned repetition = 0; repetition < _options.repeats; ++repetition)
        {
            timeRenders(file, measured, ok);
#if OSGRT_BENCH_HAS_EMBREE
            for (Measured& m : measured)
                if (m.ok) traceEmbree(embree, tieDistance, m, repetition == 0);
#endif
        }
        const Measured* bvh = nullptr;
        for (const Measured& m : measured)
            if (m.ok && m.row.accel == "bvh") bvh = &m;
        for (Measured& m : measured)
        {
            if (!m.ok) continue;
            ScalingRow& row = m.row;
            if (bvh && bvh->row.width == row.width && bvh->row.height == row.height &&
                bvh->repetitions.size() == m.repetitions.size())
            {
                std::vector<double> ratios;
                for (std::size_t i = 0; i < m.repetitions.size(); ++i)
                    if (bvh->repetitions[i].passMs > 0.0)
                        ratios.push_back(m.repetitions[i].passMs / bvh->repetitions[i].passMs);
                if (!ratios.empty()) row.passOverBvh = spreadOf(ratios);
            }
            const ScalingRepeatSummary summary =
                summariseRepetitions(m.repetitions, row.reflectionRays);
            row.repeats = summary.repeats;
            row.frameMs = summary.frameMs;
            row.passMs = summary.passMs;
            row.gpuRaysPerSecond = summary.gpuRaysPerSecond;
            row.embreeRaysPerSecond = summary.embreeRaysPerSecond;
            row.embree8RaysPerSecond = summary.embree8RaysPerSecond;
            row.gpuOverEmbree = summary.gpuOverEmbree;
            row.gpuOverEmbree8 = summary.gpuOverEmbree8;
#if OSGRT_BENCH_HAS_EMBREE
            row.embreeBuildMs = embree.buildSeconds() * 1e3;
            row.embree8Native = embree.nativeRay8();
#endif
            printRow(row);
            rows.push_back(row);
            if (row.glErrors > 0)
                ok = fail("'" + file + "' " + row.accel + ": " + std::to_string(row.glErrors) +
                          " OpenGL error(s)");
        }
        return ok;
    }

private:
    /// One structure's row while its repetitions are measured.
    struct Measured
    {
        ScalingAcceleration accel;
        ScalingRow row;
        bool ok = true;
        GpuReflectionRays gpu;
        anchor::RayPackets8 packets;
        std::vector<ScalingRepetition> repetitions;
    };

    ScalingRow configuredRow(long requested, std::size_t triangles,
                             const ScalingAcceleration& accel) const
    {
        ScalingRow row;
        row.requestedTriangles = requested;
        row.triangles = triangles;
        row.accel = accel.name;
        row.options = timedOptions(accel);
        row.reducedSize = reduced(accel, triangles);
        row.width = row.reducedSize ? _options.reducedWidth : _options.width;
        row.height = row.reducedSize ? _options.reducedHeight : _options.height;
        row.frames = _options.frames;
        return row;
    }

    /// One repetition's timed renders, appended to each structure's m.repetitions: the
    /// structures measured at one image size share one viewer and take turns frame by frame
    /// (renderAlternating), so that their ratios hold on a machine whose load changes. A
    /// failed render sets m.ok and ok false; GL errors of a shared render count for each of its
    /// structures.
    void timeRenders(const std::string& file, std::vector<Measured>& measured, bool& ok)
    {
        std::vector<bool> done(measured.size(), false);
        for (std::size_t first = 0; first < measured.size(); ++first)
        {
            if (done[first] || !measured[first].ok) continue;
            std::vector<Measured*> group;
            std::vector<std::string> variants;
            for (std::size_t i = first; i < measured.size(); ++i)
                if (!done[i] && measured[i].ok &&
                    measured[i].row.width == measured[first].row.width &&
                    measured[i].row.height == measured[first].row.height)
                {
                    done[i] = true;
                    group.push_back(&measured[i]);
                    variants.push_back(measured[i].row.options);
                }
            _glErrors->reset();
            const std::vector<RenderResult> timed =
                renderAlternating(request(file + ".raytrace", "", group.front()->row.width,
                                          group.front()->row.height, group.front()->row.frames),
                                  variants);
            const unsigned int errors = _glErrors->getCount();
            for (std::size_t i = 0; i < group.size(); ++i)
            {
                Measured& m = *group[i];
                if (!timed[i].ok)
                {
                    m.ok = false;
                    ok = fail(timed[i].error);
                    continue;
                }
                _environment.noteRenderer(timed[i].gl.vendor, timed[i].gl.renderer,
                                          timed[i].gl.version);
                m.row.glErrors += errors;
                ScalingRepetition repetition;
                repetition.frameMs = spreadOf(times(timed[i], false)).median;
                repetition.passMs = spreadOf(times(timed[i], true)).median;
                m.repetitions.push_back(repetition);
            }
        }
    }

#if OSGRT_BENCH_HAS_EMBREE
    /// Embree single-ray and in packets on m's rays, into its last repetition; the first
    /// repetition's hits also give the agreements.
    void traceEmbree(const anchor::EmbreeScene& embree, double tieDistance, Measured& m,
                     bool agreements) const
    {
        const anchor::AnchorTraceResult single =
            anchor::traceFirstHits(embree, m.gpu.rays, 0, _options.embreeSeconds);
        const anchor::AnchorTraceResult packets =
            anchor::traceFirstHits8(embree, m.gpu.rays, m.packets, 0, _options.embreeSeconds);
        m.repetitions.back().embreeRaysPerSecond = single.raysPerSecond;
        m.repetitions.back().embree8RaysPerSecond = packets.raysPerSecond;
        if (!agreements) return;
        m.row.embreeRays = m.gpu.rays.size();
        m.row.embreeThreads = single.threads;
        m.row.firstHitAgreement = firstHitAgreement(single.hits, m.gpu.hits, tieDistance);
        m.row.embree8FirstHitAgreement = firstHitAgreement(packets.hits, single.hits, tieDistance);
    }
#endif

    static void printRow(const ScalingRow& row)
    {
        auto spread = [](const Spread& value, double scale)
        {
            std::ostringstream text;
            text << value.median * scale << " (" << value.min * scale << "-" << value.max * scale
                 << ")";
            return text.str();
        };
        std::cout << program << ": scaling " << row.triangles << " triangles, " << row.accel
                  << (row.reducedSize ? " (reduced size)" : "") << " " << row.width << "x"
                  << row.height << ", median (min-max) of " << row.repeats << " repetitions: frame "
                  << row.frameMs.median << " ms, reflection pass " << spread(row.passMs, 1.0)
                  << " ms, " << spread(row.gpuRaysPerSecond, 1e-6) << " M rays/s; per ray "
                  << row.work.stepsPerRay << " steps, " << row.work.nodeFetchesPerRay
                  << " node fetches, " << row.work.triangleTestsPerRay << " triangle tests; pass "
                  << spread(row.passOverBvh, 1.0) << " x bvh's; ";
#if OSGRT_BENCH_HAS_EMBREE
        std::cout << "Embree rtcIntersect1 " << spread(row.embreeRaysPerSecond, 1e-6)
                  << " M rays/s, rtcIntersect8 (" << (row.embree8Native ? "native" : "emulated")
                  << ") " << spread(row.embree8RaysPerSecond, 1e-6) << " M rays/s on "
                  << row.embreeThreads << " threads (build " << row.embreeBuildMs
                  << " ms); GPU/Embree1 " << spread(row.gpuOverEmbree, 1.0) << ", GPU/Embree8 "
                  << spread(row.gpuOverEmbree8, 1.0) << "; first hits agree "
                  << 100.0 * row.firstHitAgreement << " %, packets as single rays "
                  << 100.0 * row.embree8FirstHitAgreement << " %" << std::endl;
#else
        // A build without Embree (the device bundle's) leaves the anchor columns at 0.
        std::cout << "no Embree anchor in this build" << std::endl;
#endif
    }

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

    static RenderRequest request(const std::string& file, const std::string& readerOptions,
                                 int width, int height, unsigned int frames)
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
        return request;
    }

    RenderResult render(const std::string& file, const std::string& readerOptions, int width,
                        int height, unsigned int frames)
    {
        RenderResult result = renderTimed(request(file, readerOptions, width, height, frames));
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

    /// The structure's traversal counts per ray at the row's size.
    bool readWork(const std::string& file, const ScalingAcceleration& accel, int width, int height,
                  TraversalCounts& work)
    {
        const RenderResult counted =
            render(file, timedOptions(accel) + " debug=traversal-counts", width, height, 1);
        if (!counted.ok) return fail(counted.error);
        std::string error;
        if (!readTraversalCounts(toFloatImage(*counted.image), work, error))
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
