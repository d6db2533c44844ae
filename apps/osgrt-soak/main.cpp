// osgrt-soak: renders a scene headless for many frames, replacing the viewer's scene with a fresh
// load of the same file at a fixed interval, and fails when memory or GL objects grow after the
// warm-up. See usage() for the command line.

#include "ResourceSample.h"

#include "cli/ArgumentCursor.h"
#include "headless/GLErrorCounter.h"
#include "headless/GLInfo.h"
#include "headless/HeadlessViewer.h"

#include <osgDB/ReadFile>
#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <limits>
#include <vector>

namespace
{

const char* const program = "osgrt-soak";

struct SoakOptions
{
    std::string sceneFile;
    long frames = 10000;
    long reloadEvery = 1000;
    long warmUpReloads = 4;
    long rssGrowthKiB = 3072;
    int width = 64;
    int height = 64;
};

const char* usage()
{
    return "usage: osgrt-soak FILE [--frames N] [--reload-every M] [--warm-up R]\n"
           "                  [--rss-growth-kib K] [--size WxH] [--backend auto|osmesa|egl]\n"
           "  Renders FILE (e.g. scenes/animated-mirror.osgt.raytrace) headless for N frames\n"
           "  (default 10000) at WxH (default 64x64), and every M frames (default 1000) samples\n"
           "  resident memory and GL object counts, then replaces the scene with a fresh load of\n"
           "  FILE. Fails (exit 1) when, after the first R reloads (default 4), resident memory\n"
           "  grows by more than K KiB (default 3072) or any GL object count grows, or on a GL\n"
           "  error. Exit 2: bad command line; 3: FILE loads nothing; 4: no context.\n";
}

enum class SoakParse
{
    Run,
    ShowHelp,
    Invalid
};

SoakParse parseOptions(int argc, char** argv, SoakOptions& options, std::string& error)
{
    osgrt::cli::ArgumentCursor args(argc, argv);
    const long most = std::numeric_limits<long>::max();
    while (args.next())
    {
        if (args.isHelp()) return SoakParse::ShowHelp;
        if (args.is("--frames"))
            args.wholeNumber(options.frames, 0, most, "a whole number");
        else if (args.is("--reload-every"))
            args.wholeNumber(options.reloadEvery, 0, most, "a whole number");
        else if (args.is("--warm-up"))
            args.wholeNumber(options.warmUpReloads, 0, most, "a whole number");
        else if (args.is("--rss-growth-kib"))
            args.wholeNumber(options.rssGrowthKiB, 0, most, "a whole number");
        else if (args.is("--size"))
            args.imageSize(options.width, options.height, 1, 4096);
        else
            args.sceneFile(options.sceneFile);
    }
    if (args.failed())
        error = args.error();
    else if (options.sceneFile.empty())
        error = "no FILE given";
    else if (options.reloadEvery < 1 || options.frames < options.reloadEvery)
        error = "--reload-every must be in 1..--frames";
    return error.empty() ? SoakParse::Run : SoakParse::Invalid;
}

/// Names each GL object count of `later` that is above `baseline`'s.
std::string grownCounts(const osgrt::ResourceSample& baseline, const osgrt::ResourceSample& later)
{
    const struct
    {
        const char* name;
        unsigned int osgrt::ResourceSample::*count;
    } counts[] = {{"OSG active textures", &osgrt::ResourceSample::textureObjectsActive},
                  {"OSG orphaned textures", &osgrt::ResourceSample::textureObjectsOrphaned},
                  {"OSG texture pool bytes", &osgrt::ResourceSample::texturePoolBytes},
                  {"OSG active buffers", &osgrt::ResourceSample::bufferObjectsActive},
                  {"OSG orphaned buffers", &osgrt::ResourceSample::bufferObjectsOrphaned},
                  {"OSG buffer pool bytes", &osgrt::ResourceSample::bufferPoolBytes},
                  {"GL textures", &osgrt::ResourceSample::glTextures},
                  {"GL buffers", &osgrt::ResourceSample::glBuffers},
                  {"GL display lists", &osgrt::ResourceSample::glDisplayLists},
                  {"GL programs", &osgrt::ResourceSample::glPrograms},
                  {"GL shaders", &osgrt::ResourceSample::glShaders}};
    std::string grown;
    for (const auto& count : counts)
        if (later.*count.count > baseline.*count.count)
            grown += std::string(grown.empty() ? "" : ", ") + count.name + " " +
                     std::to_string(baseline.*count.count) + " -> " +
                     std::to_string(later.*count.count);
    return grown;
}

int soak(const SoakOptions& options)
{
    osg::ref_ptr<osgrt::GLErrorCounter> glErrors = osgrt::installGLErrorCounter();
    osg::ref_ptr<osg::Node> scene = osgDB::readRefNodeFile(options.sceneFile);
    if (!scene)
    {
        std::cerr << program << ": '" << options.sceneFile << "' loads nothing" << std::endl;
        return 3;
    }

    osgViewer::Viewer viewer;
    viewer.setCameraManipulator(new osgGA::TrackballManipulator);
    viewer.setSceneData(scene.get());
    scene = nullptr; // the viewer holds the only reference, so a reload releases it
    osgrt::HeadlessSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    std::string error;
    osg::ref_ptr<osgrt::HeadlessGraphicsContext> context =
        osgrt::setUpHeadlessViewer(viewer, settings, error);
    if (!context)
    {
        std::cerr << program << ": cannot create the offscreen OpenGL context: " << error
                  << std::endl;
        return 4;
    }
    viewer.realize();
    if (!viewer.isRealized() || !context->makeCurrent())
    {
        std::cerr << program << ": cannot use the offscreen OpenGL context: " << context->getError()
                  << std::endl;
        return 4;
    }
    osgrt::printBackend(std::cout, program, *context);
    osgrt::printGLInfo(std::cout, program, osgrt::queryCurrentGLInfo());
    context->releaseContext();

    // A fixed step makes the animation, and so each run's frames, the same whatever the speed.
    const double secondsPerFrame = 1.0 / 60.0;
    std::vector<osgrt::ResourceSample> samples;
    const auto start = std::chrono::steady_clock::now();
    for (long frame = 1; frame <= options.frames; ++frame)
    {
        viewer.frame(double(frame) * secondsPerFrame);
        if (frame != 1 && frame % options.reloadEvery != 0) continue;
        samples.push_back(osgrt::sampleResources(*context, unsigned(frame)));
        std::cout << program << ": " << samples.back() << std::endl;
        if (frame % options.reloadEvery != 0 || frame == options.frames) continue;
        osg::ref_ptr<osg::Node> fresh = osgDB::readRefNodeFile(options.sceneFile);
        if (!fresh)
        {
            std::cerr << program << ": reload " << frame / options.reloadEvery << " of '"
                      << options.sceneFile << "' loads nothing" << std::endl;
            return 3;
        }
        viewer.setSceneData(fresh.get());
    }
    const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
    const unsigned int glErrorCount = glErrors->getCount();
    glErrors->uninstall();

    // samples[0] is frame 1, samples[r] the sample just before reload r (r = 1, 2, ...).
    const std::size_t warm =
        std::min<std::size_t>(std::size_t(options.warmUpReloads), samples.size() - 1);
    const osgrt::ResourceSample& first = samples.front();
    const osgrt::ResourceSample& baseline = samples[warm];
    const osgrt::ResourceSample& last = samples.back();
    long peakGrowth = 0;
    std::string grown;
    for (std::size_t i = warm + 1; i < samples.size(); ++i)
    {
        peakGrowth = std::max(peakGrowth, samples[i].residentKiB - baseline.residentKiB);
        const std::string counts = grownCounts(baseline, samples[i]);
        if (!counts.empty() && grown.empty())
            grown = "at frame " + std::to_string(samples[i].frame) + ": " + counts;
    }
    const long reloads = (options.frames - 1) / options.reloadEvery;
    std::cout << program << ": summary: frames " << options.frames << ", reloads " << reloads
              << ", size " << options.width << "x" << options.height << ", seconds "
              << seconds.count() << ", rss KiB at frame 1 " << first.residentKiB
              << ", after warm-up (frame " << baseline.frame << ") " << baseline.residentKiB
              << ", at the end " << last.residentKiB << ", largest growth after warm-up "
              << peakGrowth << " (bound " << options.rssGrowthKiB << "), GL errors " << glErrorCount
              << std::endl;
    std::cout << program << ": GL objects at frame 1: " << osgrt::glObjectCounts(first)
              << std::endl;
    std::cout << program << ": GL objects after warm-up: " << osgrt::glObjectCounts(baseline)
              << std::endl;
    std::cout << program << ": GL objects at the end: " << osgrt::glObjectCounts(last) << std::endl;

    int status = 0;
    if (peakGrowth > options.rssGrowthKiB)
    {
        std::cout << program << ": FAIL: resident memory grew " << peakGrowth
                  << " KiB after the warm-up, more than " << options.rssGrowthKiB << std::endl;
        status = 1;
    }
    if (!grown.empty())
    {
        std::cout << program << ": FAIL: GL objects grew after the warm-up " << grown << std::endl;
        status = 1;
    }
    if (glErrorCount > 0)
    {
        std::cout << program << ": FAIL: " << glErrorCount << " GL error(s)" << std::endl;
        status = 1;
    }
    if (status == 0) std::cout << program << ": PASS" << std::endl;
    return status;
}

} // namespace

int main(int argc, char** argv)
{
    SoakOptions options;
    std::string error;
    switch (parseOptions(argc, argv, options, error))
    {
    case SoakParse::ShowHelp:
        std::cout << usage();
        return 0;
    case SoakParse::Invalid:
        return osgrt::cli::reportUsageError(program, error);
    case SoakParse::Run:
        break;
    }
    return soak(options);
}
