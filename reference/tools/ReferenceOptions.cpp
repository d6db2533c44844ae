#include "ReferenceOptions.h"

#include "cli/ArgumentCursor.h"
#include "cli/CommandLineValues.h"

#include <sstream>

namespace osgrt::reference
{

ReferenceParse parseReferenceOptions(int argc, char** argv, ReferenceOptions& options,
                                     std::string& error)
{
    cli::ArgumentCursor args(argc, argv);
    CameraRequest& camera = options.camera;
    bool cameraGiven = false, homeGiven = false;
    while (args.next())
    {
        if (args.isHelp()) return ReferenceParse::ShowHelp;
        if (args.is("-o"))
            args.text(options.outputFile, "an OpenEXR file name, e.g. ref.exr");
        else if (args.is("--mask"))
            args.text(options.maskFile, "an OpenEXR file name");
        else if (args.is("--interior"))
            args.text(options.interiorFile, "an OpenEXR file name");
        else if (args.is("--spp"))
        {
            long count = 0;
            if (args.wholeNumber(count, 1, SubPixelPattern::maxSamplesPerPixel,
                                 SubPixelPattern::validCountText()) &&
                !SubPixelPattern::isValidCount(int(count)))
                args.reject(std::to_string(count), "expected " + SubPixelPattern::validCountText());
            options.samplesPerPixel = int(count);
        }
        else if (args.is("--first-hit"))
            args.text(options.firstHitFile, "an OpenEXR file name");
        else if (args.is("--reflection"))
            args.text(options.reflectionFile, "an OpenEXR file name");
        else if (args.is("--reflection-first-hit"))
            args.text(options.reflectionFirstHitFile, "an OpenEXR file name");
        else if (args.is("-O"))
            args.text(options.readerOptions, "an osgDB options string");
        else if (args.is("--size"))
            args.imageSize(camera.width, camera.height, 1, ReferenceOptions::maxImageSize);
        else if (args.is("--camera"))
            cameraGiven = args.camera(camera.eye, camera.center, camera.up);
        else if (args.is("--home"))
            homeGiven = true;
        else if (args.is("--depth"))
            args.wholeNumber(options.maxDepth, 0, ReferenceOptions::maxDepthLimit);
        else if (args.is("--time"))
            args.number(options.animationTime, 0.0, cli::noUpperBound, "seconds >= 0");
        else
            args.sceneFile(options.sceneFile);
    }
    if (args.failed())
    {
        error = args.error();
        return ReferenceParse::Invalid;
    }
    if (cameraGiven) camera.home = false;
    if (!cli::checkSceneAndCamera(options.sceneFile, cameraGiven, homeGiven, error))
        return ReferenceParse::Invalid;
    if (options.outputFile.empty())
    {
        error = "no output given (-o out.exr)";
        return ReferenceParse::Invalid;
    }
    return ReferenceParse::Run;
}

std::string referenceUsage()
{
    std::ostringstream text;
    text << "Usage: osgrt-reference FILE -o out.exr [--size WxH]\n"
            "                       [--camera ex,ey,ez,cx,cy,cz,ux,uy,uz | --home] [--depth N]\n"
            "                       [--spp N] [--mask mask.exr] [--interior interior.exr]\n"
            "                       [--first-hit hit.exr]\n"
            "                       [--reflection refl.exr] [--reflection-first-hit rhit.exr]\n"
            "                       [-O \"options\"] [--time T]\n"
            "\n"
            "Ray traces FILE (anything osgDB reads, pseudo-loaders included, but not the\n"
            ".raytrace wrapper: give the model itself) on the CPU in double precision with the\n"
            "shading model of docs/shading-model.md, from the camera osgrt-render would use.\n"
            "\n"
            "  -o FILE           the image: float RGBA OpenEXR, top row first\n"
            "  --size WxH        image size (default 640x480)\n"
            "  --camera ...      look from eye to centre with the given up vector\n"
            "  --home            the TrackballManipulator's home view (default)\n"
            "  --depth N         reflection bounces, 0.."
         << ReferenceOptions::maxDepthLimit
         << " (default 5; 0: no reflections)\n"
            "  --spp N           samples per pixel, a square number in 1.."
         << SubPixelPattern::maxSamplesPerPixel
         << " (default 1:\n"
            "                    the pixel centre); N > 1: the mean of sqrt(N) x sqrt(N)\n"
            "                    strata, each jittered (fixed seed), for the image only\n"
            "  --mask FILE       R,G,B = 1 where the primary hit is reflective (pixel centre)\n"
            "  --interior FILE   R,G,B = 1 where all N sub-samples hit the same mirror and\n"
            "                    then the same drawables along the reflection path\n"
            "  --first-hit FILE  channels drawable, triangle, t of the primary hit (-1: none)\n"
            "  --reflection FILE RGB = traced reflection, A = coefficient (what pass 2 blends)\n"
            "  --reflection-first-hit FILE\n"
            "                    drawable, triangle, t of the first reflection ray's hit (-1:\n"
            "                    none, or no reflection ray)\n"
            "  -O OPTIONS        the raytrace plugin's option string, parsed as the plugin\n"
            "                    parses it (and passed on as the osgDB::Options for loading):\n"
            "                    reflect=GLOB:COEF marks nodes reflective, floor=COEF adds\n"
            "                    the plugin's ground plane, depth=N replaces --depth\n"
            "  --time T          run the scene's update callbacks at simulation times 0 and T\n"
            "                    first (animations), as osgrt-render --frame-time shows them\n"
            "\n"
            "Exit status: 0 ok, 2 bad command line, 3 scene not readable, 7 writing failed.\n";
    return text.str();
}

} // namespace osgrt::reference
