#include "BenchOptions.h"

#include "cli/ArgumentCursor.h"
#include "cli/CommandLineValues.h"
#include "options/RaytraceOptions.h"

#include <limits>
#include <sstream>

namespace osgrt::bench
{
namespace
{

std::string methodNames()
{
    std::string names;
    for (IntersectionMethod method : allIntersectionMethods())
        names += (names.empty() ? "" : ",") + std::string(intersectionMethodName(method));
    return names;
}

bool knownMethod(const std::string& name)
{
    for (IntersectionMethod method : allIntersectionMethods())
        if (name == intersectionMethodName(method)) return true;
    return false;
}

} // namespace

BenchParse parseBenchOptions(int argc, char** argv, BenchOptions& options, std::string& error)
{
    cli::ArgumentCursor args(argc, argv);
    while (args.next())
    {
        if (args.isHelp()) return BenchParse::ShowHelp;
        if (args.is("--size"))
            args.imageSize(options.width, options.height, 1, BenchOptions::maxImageSize);
        else if (args.is("--frames"))
            args.wholeNumber(options.frames, 1u, BenchOptions::maxFrames);
        else if (args.is("--scenes"))
            args.list(options.scenes, "comma-separated scene files");
        else if (args.is("--methods"))
        {
            const std::string accepted = "comma-separated methods of " + methodNames();
            if (args.list(options.methods, accepted))
                for (const std::string& method : options.methods)
                    if (!knownMethod(method))
                    {
                        args.reject(method, "expected an intersection method of " + methodNames());
                        break;
                    }
        }
        else if (args.is("--options"))
        {
            std::string why;
            options.extraSettings = RaytraceOptions();
            if (args.text(options.extraOptions, "raytrace options, e.g. \"depth=2\"") &&
                !applyRaytraceOptions(options.extraOptions, options.extraSettings, why))
                args.reject(options.extraOptions, why);
        }
        else if (args.is("--alternate"))
        {
            std::string why;
            RaytraceOptions parsed;
            if (args.text(options.alternateOptions, "raytrace options, e.g. \"disable=NAME\"") &&
                !applyRaytraceOptions(options.alternateOptions, parsed, why))
                args.reject(options.alternateOptions, why);
        }
        else if (args.is("--scaling"))
        {
            std::vector<std::string> sizes;
            const std::string accepted = "comma-separated triangle counts in 1.." +
                                         std::to_string(BenchOptions::maxScalingTriangles);
            options.scalingSizes.clear();
            if (args.list(sizes, accepted))
                for (const std::string& size : sizes)
                {
                    long triangles = 0;
                    if (!cli::parseWholeNumber(size, triangles) || triangles < 1 ||
                        triangles > BenchOptions::maxScalingTriangles)
                    {
                        args.reject(size, "expected " + accepted);
                        break;
                    }
                    options.scalingSizes.push_back(triangles);
                }
        }
        else if (args.is("--scaling-dir"))
            args.text(options.scalingDir, "a folder");
        else if (args.is("--reduced-size"))
            args.imageSize(options.reducedWidth, options.reducedHeight, 1,
                           BenchOptions::maxImageSize);
        else if (args.is("--reduce-above"))
            args.wholeNumber(options.reduceAbove, 0, std::numeric_limits<long>::max(),
                             "a whole number of triangles, 0 or more");
        else if (args.is("--repeat"))
            args.wholeNumber(options.repeats, 1u, BenchOptions::maxRepeats);
        else if (args.is("--embree-seconds"))
            args.number(options.embreeSeconds, 0.0, 60.0, "a number of seconds in 0..60");
        else if (args.is("--csv"))
            args.text(options.csvFile, "a CSV file name");
        else if (args.is("--json"))
            args.text(options.jsonFile, "a JSON file name");
        else if (args.is("--views"))
            args.text(options.viewsFile, "a views file name");
        else
            args.unknownOption();
    }
    if (args.failed())
    {
        error = args.error();
        return BenchParse::Invalid;
    }
    if (options.viewsFile.empty()) options.viewsFile = defaultViewsFile();
    return BenchParse::Run;
}

std::string benchUsage()
{
    std::ostringstream text;
    text << "Usage: osgrt-bench [--size WxH] [--frames N] [--scenes a.osgt,b.osgt | --scaling "
            "N,N...]\n"
            "                   [--methods "
         << methodNames()
         << "] [--options \"raytrace options\"]\n"
            "                   [--alternate \"raytrace options\"]\n"
            "                   [--views views.txt] [--csv out.csv] [--json out.json]\n"
            "                   [--backend auto|osmesa|egl]\n"
            "\n"
            "Measures speed against accuracy of the raytrace plugin's reflection pass. For each\n"
            "scene and intersection method it renders N frames headless (OSMesa or EGL, see\n"
            "osgrt-render --help on --backend) and reports\n"
            "the time to complete the frame and the reflection pass (glFinish fences; median,\n"
            "min, max; one untimed warm-up frame), the frame time of the scene without\n"
            ".raytrace, reflection rays per second (counted with the plugin's debug=first-hit\n"
            "output: the first ray of every mirror pixel and each bounce), the fraction of first\n"
            "reflection hits that differ from the CPU reference tracer's and the image error\n"
            "over the mirror pixels against the reference renderer.\n"
            "\n"
            "  --size WxH      image size (default 320x240)\n"
            "  --frames N      timed frames per configuration (default 5)\n"
            "  --scenes LIST   scene files (default: every scene with mirrors in\n"
            "                  "
         << sceneFolder()
         << ")\n"
            "  --methods LIST  intersection methods (default: all, "
         << methodNames()
         << ")\n"
            "  --options TEXT  raytrace options after the bench's mode=shader-reflective\n"
            "                  method=NAME (later options win), e.g. \"depth=2\"\n"
            "  --alternate TEXT  per scene and method, the reflection pass also with these\n"
            "                  options added (e.g. \"disable=scene-features\"), the two taking\n"
            "                  turns frame by frame in one viewer; prints both and their ratio\n"
            "  --views FILE    camera per scene, lines 'SCENE ex,ey,ez,cx,cy,cz,ux,uy,uz';\n"
            "                  others use the home view (default:\n"
            "                  "
         << defaultViewsFile()
         << ")\n"
            "  --scaling LIST  instead of the scenes: the scaling scene at these triangle counts\n"
            "                  (e.g. 1000,10000,100000,1000000), each generated into\n"
            "                  --scaling-dir DIR (default scaling-scenes) and measured with every\n"
            "                  acceleration structure, plus Embree single-ray and in packets of\n"
            "                  8 (4x2 pixels) on the GPU's own reflection rays (read back with\n"
            "                  debug=reflection-origin/direction)\n"
            "  --repeat N      with --scaling: measure each size N times (default 3), the GPU's\n"
            "                  renders and Embree interleaved; median, min and max over them\n"
            "  --reduce-above N  with --scaling: accel=spheres on more than N triangles is\n"
            "                  measured at --reduced-size WxH (default 160x120; 0: never)\n"
            "  --embree-seconds S  trace the rays with Embree for at least S s (default 1)\n"
            "  --csv FILE      one row per scene and method, machine and GL renderer included\n"
            "  --json FILE     the same as JSON\n"
            "\n"
            "Exit status: 0 ok, 1 a configuration failed or had GL errors, 2 bad command line,\n"
            "7 an output could not be written.\n";
    return text.str();
}

std::string sceneFolder()
{
    return OSGRT_BENCH_SCENE_FOLDER;
}

std::string defaultViewsFile()
{
    return OSGRT_BENCH_VIEWS_FILE;
}

} // namespace osgrt::bench
