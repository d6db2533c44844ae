// osgrt-reference: the CPU reference renderer. See referenceUsage() for the command line and
// docs/shading-model.md for what it computes.

#include "ReferenceOptions.h"

#include "../image/ExrFile.h"
#include "../tracer/ReferenceRenderer.h"
#include "../tracer/ViewerCamera.h"

#include "cli/ArgumentCursor.h"
#include "collect/SceneCollector.h"
#include "floor/GroundPlane.h"
#include "options/RaytraceOptions.h"

#include <osgDB/FileNameUtils>
#include <osgDB/Options>
#include <osgDB/ReadFile>
#include <osgUtil/UpdateVisitor>

#include <osg/FrameStamp>

#include <chrono>
#include <iostream>

namespace
{

const char* const program = "osgrt-reference";

enum ExitCode
{
    EXIT_OK = 0,
    EXIT_USAGE = osgrt::cli::usageExitCode,
    EXIT_SCENE = 3,
    EXIT_OUTPUT = 7
};

int fail(int code, const std::string& message)
{
    std::cerr << program << ": " << message << std::endl;
    return code;
}

int run(const osgrt::reference::ReferenceOptions& options)
{
    using namespace osgrt::reference;

    if (osgDB::getLowerCaseFileExtension(options.sceneFile) == "raytrace")
        return fail(EXIT_USAGE, "'" + options.sceneFile +
                                    "': give the model without '.raytrace'; the reference traces "
                                    "the original scene (reflect= rules go in -O)");

    // -O is read by the plugin's own parser, so a string means here what it means to the
    // plugin; the tracer uses its reflect= rules, floor=, a depth= (which replaces --depth) and
    // lod= (lod=cones traces ray cones, reference/tracer/RayCones.h).
    osgrt::RaytraceOptions settings;
    settings.depth = options.maxDepth;
    std::string error;
    if (!osgrt::applyRaytraceOptions(options.readerOptions, settings, error))
        return fail(EXIT_USAGE, "options: " + error);
    std::cout << program << ": options: " << osgrt::describeRaytraceOptions(settings) << std::endl;
    osgrt::CollectOptions collectOptions;
    collectOptions.reflectRules = settings.reflectRules;

    osg::ref_ptr<osgDB::Options> readerOptions = new osgDB::Options(options.readerOptions);
    osg::ref_ptr<osg::Node> scene = osgDB::readRefNodeFile(options.sceneFile, readerOptions.get());
    if (!scene) return fail(EXIT_SCENE, "cannot read a scene from '" + options.sceneFile + "'");

    if (options.animationTime >= 0.0)
    {
        // Two update traversals, as the viewer's first frame and the frame at T would run.
        for (double time : {0.0, options.animationTime})
        {
            osg::ref_ptr<osg::FrameStamp> stamp = new osg::FrameStamp;
            stamp->setReferenceTime(time);
            stamp->setSimulationTime(time);
            osgUtil::UpdateVisitor update;
            update.setFrameStamp(stamp.get());
            update.setTraversalNumber(stamp->getFrameNumber());
            scene->accept(update);
        }
    }

    // The plugin's floor (floor/GroundPlane.h), so that both trace the same scene; it reports
    // the model's bound, so the home view is the model's here as there.
    if (settings.floor.present)
    {
        osg::ref_ptr<osg::Group> withFloor = osgrt::addGroundPlane(*scene, settings.floor, error);
        if (withFloor)
            scene = withFloor;
        else
            std::cerr << program << ": warning: " << error << std::endl;
    }

    ViewerCamera camera;
    if (!ViewerCamera::create(*scene, options.camera, camera, error))
        return fail(EXIT_SCENE, error);

    const osgrt::CollectedScene collected = osgrt::collectScene(*scene, collectOptions);
    std::cout << program << ": " << collected.summary() << std::endl;
    for (const std::string& warning : collected.warnings)
        std::cerr << program << ": warning: " << warning << std::endl;
    for (const std::string& notice : collected.notices)
        std::cout << program << ": " << notice << std::endl;

    const auto start = std::chrono::steady_clock::now();
    const ReferenceImages images =
        renderReference(collected, camera, settings.depth, options.samplesPerPixel,
                        settings.lod == osgrt::TextureLod::Cones);
    const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
    std::cout << program << ": traced " << camera.width() << "x" << camera.height() << ", depth "
              << settings.depth << ", " << options.samplesPerPixel << " spp, in " << seconds.count()
              << " s" << std::endl;
    for (const std::string& warning : images.warnings)
        std::cerr << program << ": warning: " << warning << std::endl;

    const std::pair<const std::string*, const FloatImage*> outputs[] = {
        {&options.outputFile, &images.colour},
        {&options.maskFile, &images.reflectiveMask},
        {&options.interiorFile, &images.interiorMask},
        {&options.firstHitFile, &images.firstHit},
        {&options.reflectionFile, &images.reflection},
        {&options.reflectionFirstHitFile, &images.reflectionFirstHit}};
    for (const auto& output : outputs)
        if (!output.first->empty() && !writeExr(*output.second, *output.first, error))
            return fail(EXIT_OUTPUT, error);
    return EXIT_OK;
}

} // namespace

int main(int argc, char** argv)
{
    osgrt::reference::ReferenceOptions options;
    std::string error;
    switch (osgrt::reference::parseReferenceOptions(argc, argv, options, error))
    {
    case osgrt::reference::ReferenceParse::ShowHelp:
        std::cout << osgrt::reference::referenceUsage();
        return EXIT_OK;
    case osgrt::reference::ReferenceParse::Invalid:
        return osgrt::cli::reportUsageError(program, error);
    case osgrt::reference::ReferenceParse::Run:
        break;
    }
    return run(options);
}
