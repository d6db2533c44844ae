// osgrt-bench: speed against accuracy of the raytrace plugin's reflection pass, per scene and
// intersection method. See benchUsage() in BenchOptions.cpp for the command line and README.md
// for what each number means.

#include "Accuracy.h"
#include "BenchOptions.h"
#include "BenchReport.h"
#include "MachineInfo.h"
#ifdef OSGRT_BENCH_HAS_SCALING
#include "ScalingBench.h"
#endif
#include "SceneViews.h"
#include "SideBySide.h"
#include "TimedRender.h"

#include "cli/ArgumentCursor.h"
#include "cli/SceneLoader.h"
#include "collect/SceneCollector.h"
#include "headless/GLErrorCounter.h"
#include "options/RaytraceOptions.h"
#include "tracer/ReferenceRenderer.h"
#include "tracer/ViewerCamera.h"

#include <osg/FrameStamp>
#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgUtil/UpdateVisitor>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>

namespace
{

const char* const program = "osgrt-bench";

enum ExitCode
{
    EXIT_OK = 0,
    EXIT_FAILED = 1,
    EXIT_USAGE = osgrt::cli::usageExitCode,
    EXIT_OUTPUT = 7
};

using namespace osgrt;
using namespace osgrt::bench;

/// Every *.osgt of the bundled scene folder, sorted; those without mirrors are skipped later.
std::vector<std::string> bundledScenes()
{
    std::vector<std::string> scenes;
    for (const std::string& name : osgDB::getSortedDirectoryContents(sceneFolder()))
        if (osgDB::getLowerCaseFileExtension(name) == "osgt")
            scenes.push_back(osgDB::concatPaths(sceneFolder(), name));
    return scenes;
}

/// One update traversal at simulation time 0, as the viewer's first frame runs it: the pose
/// TimedRender renders every frame in.
void placeAnimationsAtTimeZero(osg::Node& scene)
{
    osg::ref_ptr<osg::FrameStamp> stamp = new osg::FrameStamp;
    stamp->setReferenceTime(0.0);
    stamp->setSimulationTime(0.0);
    osgUtil::UpdateVisitor update;
    update.setFrameStamp(stamp.get());
    update.setTraversalNumber(stamp->getFrameNumber());
    scene.accept(update);
}

std::vector<double> frameTimes(const RenderResult& render, bool reflectionPass)
{
    std::vector<double> times;
    for (const GpuFrameTime& time : render.gpuTimes)
        times.push_back(reflectionPass ? time.reflectionPassMs : time.frameMs);
    return times;
}

/// Everything the bench needs of one scene that does not depend on the method.
struct SceneBaseline
{
    reference::ReferenceImages reference;
    RenderResult plain;
};

class Bench
{
public:
    Bench(const BenchOptions& options, const std::map<std::string, SceneView>& views)
        : _options(options), _views(views)
    {
        _glErrors = installGLErrorCounter();
        _environment.machine = queryMachineInfo();
    }
    ~Bench() { _glErrors->uninstall(); }

    /// Measures every method on `sceneFile`; false when something failed (printed).
    bool measureScene(const std::string& sceneFile, bool skipWithoutMirrors)
    {
        RaytraceOptions settings;
        std::string error;
        applyRaytraceOptions(raytraceOptions(""), settings, error);

        const SceneLoadResult loaded = loadScene(sceneFile, "");
        if (loaded.status != SceneLoadStatus::Loaded) return fail(loaded.error);
        placeAnimationsAtTimeZero(*loaded.scene);
        CollectOptions collectOptions;
        collectOptions.reflectRules = settings.reflectRules;
        const CollectedScene collected = collectScene(*loaded.scene, collectOptions);
        if (collected.reflectiveDrawableCount() == 0)
        {
            if (skipWithoutMirrors) return true;
            return fail("'" + sceneFile + "' has no reflective object to measure");
        }

        SceneBaseline baseline;
        const auto view = _views.find(osgDB::getSimpleFileName(sceneFile));
        _view = view == _views.end() ? nullptr : &view->second;
        reference::CameraRequest request;
        request.width = _options.width;
        request.height = _options.height;
        if (_view)
        {
            request.home = false;
            request.eye = _view->eye;
            request.center = _view->center;
            request.up = _view->up;
        }
        reference::ViewerCamera camera;
        if (!reference::ViewerCamera::create(*loaded.scene, request, camera, error))
            return fail("'" + sceneFile + "': " + error);
        baseline.reference = reference::renderReference(collected, camera, settings.depth);
        baseline.plain = render(sceneFile, "", _options.frames);
        if (!baseline.plain.ok) return fail(baseline.plain.error);

        bool ok = true;
        for (const MethodVariant& variant : variants())
            ok = measureMethod(sceneFile, variant, settings.depth, baseline) && ok;
        return ok;
    }

    bool write() const
    {
        if (!_options.csvFile.empty())
        {
            std::ofstream csv(_options.csvFile);
            writeCsv(csv, _environment, _rows);
            if (!csv) return false;
        }
        if (!_options.jsonFile.empty())
        {
            std::ofstream json(_options.jsonFile);
            writeJson(json, _environment, _rows);
            if (!json) return false;
        }
        return true;
    }

private:
    /// The bench's options for a variant's own options, then --options.
    std::string raytraceOptions(const std::string& variantOptions) const
    {
        std::string options = "mode=shader-reflective";
        if (!variantOptions.empty()) options += " " + variantOptions;
        if (!_options.extraOptions.empty()) options += " " + _options.extraOptions;
        return options;
    }

    /// One row per scene: its `method` column and the options that select it.
    struct MethodVariant
    {
        std::string label;
        std::string options;
    };

    /// Every method (or --methods); then, for the default method, each data compaction that
    /// trades precision (the shared-vertex layout's 16-bit octahedral normals) switched off, so
    /// that the speed-against-accuracy chart shows what the precision choice costs or gives.
    std::vector<MethodVariant> variants() const
    {
        std::vector<std::string> names = _options.methods;
        if (names.empty())
            for (IntersectionMethod method : allIntersectionMethods())
                names.push_back(intersectionMethodName(method));
        std::vector<MethodVariant> result;
        const std::string defaultMethod = intersectionMethodName(RaytraceOptions().method);
        for (const std::string& name : names)
        {
            result.push_back({name, "method=" + name});
            if (name == defaultMethod && _options.methods.empty())
            {
                const std::string off =
                    std::string("disable=") + tracerSpeedUpName(TracerSpeedUp::SharedVertices);
                result.push_back({name + " " + off, "method=" + name + " " + off});
            }
        }
        return result;
    }

    RenderRequest renderRequest(const std::string& file, const std::string& readerOptions,
                                unsigned int frames) const
    {
        RenderRequest request;
        request.sceneFile = file;
        request.readerOptions = readerOptions;
        request.width = _options.width;
        request.height = _options.height;
        request.frames = frames;
        if (_view)
        {
            request.homeCamera = false;
            request.eye = _view->eye;
            request.center = _view->center;
            request.up = _view->up;
        }
        return request;
    }

    RenderResult render(const std::string& file, const std::string& readerOptions,
                        unsigned int frames)
    {
        RenderResult result = renderTimed(renderRequest(file, readerOptions, frames));
        if (result.ok)
            _environment.noteRenderer(result.gl.vendor, result.gl.renderer, result.gl.version);
        return result;
    }

    bool measureMethod(const std::string& sceneFile, const MethodVariant& variant, int depth,
                       const SceneBaseline& baseline)
    {
        const std::string& method = variant.label;
        const std::string options = raytraceOptions(variant.options);
        const std::string raytraceFile = sceneFile + ".raytrace";
        _glErrors->reset();
        const RenderResult timed = render(raytraceFile, options, _options.frames);
        if (!timed.ok) return fail(timed.error);
        const RenderResult debug = render(raytraceFile, options + " debug=first-hit", 1);
        if (!debug.ok) return fail(debug.error);

        BenchRow row;
        row.scene = osgDB::getSimpleFileName(sceneFile);
        row.method = method;
        row.options = options;
        row.view = _view ? _view->text : "home";
        row.width = _options.width;
        row.height = _options.height;
        row.depth = depth;
        row.frames = _options.frames;
        row.frameMs = spreadOf(frameTimes(timed, false));
        row.passMs = spreadOf(frameTimes(timed, true));
        row.plainFrameMs = spreadOf(frameTimes(baseline.plain, false));
        row.wallFrameMs = spreadOf(timed.wallMs);

        const reference::ReferenceImages& reference = baseline.reference;
        const FirstHitAgreement hits = compareFirstHits(
            toFloatImage(*debug.image), reference.reflectionFirstHit, reference.reflectiveMask);
        row.mirrorPixels = hits.gpuMirrorPixels;
        row.reflectionRays = hits.gpuReflectionRays;
        row.comparedPixels = hits.comparedPixels;
        row.hitDisagreement = hits.hitDisagreementFraction();
        row.drawableDisagreement = hits.drawableDisagreementFraction();
        row.tRelativeErrorMedian = hits.tRelativeErrorMedian;
        row.tRelativeErrorMax = hits.tRelativeErrorMax;
        const reference::ErrorMetrics image = mirrorImageError(
            toFloatImage(*timed.image), reference.colour, reference.reflectiveMask);
        row.imageRmse = image.rmse;
        row.imageP99 = image.p99Abs;
        row.imageBadFraction = image.badFraction;
        row.glErrors = _glErrors->getCount();

        std::cout << program << ": " << row.scene << " " << method << ": frame "
                  << row.frameMs.median << " ms (plain " << row.plainFrameMs.median
                  << " ms), reflection pass " << row.passMs.median << " ms, "
                  << row.raysPerSecond() / 1e6 << " M rays/s, first hits differ "
                  << 100.0 * row.hitDisagreement << " %, mirror RMSE " << row.imageRmse
                  << ", GL errors " << row.glErrors << std::endl;
        _rows.push_back(row);
        if (row.glErrors > 0)
            return fail("'" + raytraceFile + "' " + variant.options + ": " +
                        std::to_string(row.glErrors) + " OpenGL error(s)");
        return _options.alternateOptions.empty() || measureAlternate(raytraceFile, options, row);
    }

    /// --alternate: the reflection pass with and without the extra options, frame by frame.
    bool measureAlternate(const std::string& raytraceFile, const std::string& options,
                          const BenchRow& row)
    {
        SideBySide pair;
        std::string error;
        if (!measureSideBySide(renderRequest(raytraceFile, "", _options.frames), options,
                               _options.alternateOptions, pair, error))
            return fail(error);
        std::cout << program << ": " << row.scene << " " << row.method
                  << ": side by side, reflection pass " << pair.passMs.median << " ms, with '"
                  << _options.alternateOptions << "' " << pair.otherPassMs.median << " ms: ratio "
                  << pair.ratio.median << " (" << pair.ratio.min << "-" << pair.ratio.max
                  << " over " << _options.frames << " rounds)" << std::endl;
        if (_glErrors->getCount() > row.glErrors)
            return fail("'" + raytraceFile + "' with '" + _options.alternateOptions +
                        "': OpenGL error(s)");
        return true;
    }

    static bool fail(const std::string& message)
    {
        std::cerr << program << ": " << message << std::endl;
        return false;
    }

    const BenchOptions& _options;
    const std::map<std::string, SceneView>& _views;
    const SceneView* _view = nullptr; ///< the current scene's, null for the home view
    osg::ref_ptr<GLErrorCounter> _glErrors;
    BenchEnvironment _environment;
    std::vector<BenchRow> _rows;
};

/// --scaling: the scaling scene's sizes instead of the scenes, its own CSV and JSON.
int runScalingMode(const BenchOptions& options)
{
#ifndef OSGRT_BENCH_HAS_SCALING
    (void)options;
    std::cerr << program << ": --scaling needs the Embree anchor, which was not built (Embree 3 "
              << "not found)" << std::endl;
    return EXIT_USAGE;
#else
    BenchEnvironment environment;
    environment.machine = queryMachineInfo();
    std::vector<ScalingRow> rows;
    const bool ok = runScaling(options, environment, rows);
    const ScalingRatios ratios = computeScalingRatios(rows);
    std::cout << program << ": scaling ratios: bvh speed-up over spheres "
              << ratios.bvhSpeedUpOverSpheres << ", bvh " << ratios.largestTriangles << " / "
              << ratios.tenThousandTriangles << " triangles " << ratios.bvhLargestOverTenThousand
              << ", GPU / Embree rays/s " << ratios.gpuOverEmbree << ", GPU / Embree packets "
              << ratios.gpuOverEmbree8 << " (0: not measured)" << std::endl;
    for (const std::string& note : ratios.notes)
        std::cout << program << ":   " << note << std::endl;
    bool written = true;
    if (!options.csvFile.empty())
    {
        std::ofstream csv(options.csvFile);
        writeScalingCsv(csv, environment, rows);
        written = written && bool(csv);
    }
    if (!options.jsonFile.empty())
    {
        std::ofstream json(options.jsonFile);
        writeScalingJson(json, environment, options, rows, ratios);
        written = written && bool(json);
    }
    if (!written)
    {
        std::cerr << program << ": cannot write '" << options.csvFile << "' or '"
                  << options.jsonFile << "'" << std::endl;
        return EXIT_OUTPUT;
    }
    return ok ? EXIT_OK : EXIT_FAILED;
#endif
}

} // namespace

int main(int argc, char** argv)
{
    BenchOptions options;
    std::string error;
    switch (parseBenchOptions(argc, argv, options, error))
    {
    case BenchParse::ShowHelp:
        std::cout << benchUsage();
        return EXIT_OK;
    case BenchParse::Invalid:
        return cli::reportUsageError(program, error);
    case BenchParse::Run:
        break;
    }
    // As the plugin and osgrt-reference print theirs (raytrace.option_strings_parse_alike).
    std::cout << program << ": options: " << describeRaytraceOptions(options.extraSettings)
              << std::endl;

    if (!options.scalingSizes.empty()) return runScalingMode(options);

    const bool bundled = options.scenes.empty();
    const std::vector<std::string> scenes = bundled ? bundledScenes() : options.scenes;
    std::map<std::string, SceneView> views;
    if (!readSceneViews(options.viewsFile, views, error))
    {
        std::cerr << program << ": " << error << std::endl;
        return EXIT_USAGE;
    }
    Bench bench(options, views);
    bool ok = !scenes.empty();
    if (scenes.empty())
        std::cerr << program << ": no scene in '" << sceneFolder() << "'" << std::endl;
    for (const std::string& scene : scenes)
        ok = bench.measureScene(scene, bundled) && ok;
    if (!bench.write())
    {
        std::cerr << program << ": cannot write '" << options.csvFile << "' or '"
                  << options.jsonFile << "'" << std::endl;
        return EXIT_OUTPUT;
    }
    return ok ? EXIT_OK : EXIT_FAILED;
}
