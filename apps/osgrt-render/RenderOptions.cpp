#include "RenderOptions.h"

#include "cli/ArgumentCursor.h"
#include "cli/CommandLineValues.h"

#include <sstream>
#include <vector>

namespace osgrt
{

namespace
{

bool isGLVersion(const std::string& text)
{
    const std::vector<std::string> parts = cli::split(text, '.');
    long major = 0, minor = 0;
    return parts.size() == 2 && cli::parseWholeNumber(parts[0], major) &&
           cli::parseWholeNumber(parts[1], minor) && major >= 1;
}

} // namespace

ParseResult parseRenderOptions(int argc, char** argv, RenderOptions& options, std::string& error)
{
    cli::ArgumentCursor args(argc, argv);
    bool cameraGiven = false, homeGiven = false;
    while (args.next())
    {
        if (args.isHelp()) return ParseResult::ShowHelp;
        if (args.isVersion()) return ParseResult::ShowVersion;
        if (args.is("-o"))
            args.text(options.outputFile, "an image file name, e.g. out.exr");
        else if (args.is("--png"))
            args.text(options.previewFile, "a PNG file name");
        else if (args.is("--size"))
            args.imageSize(options.width, options.height, RenderOptions::minImageSize,
                           RenderOptions::maxImageSize);
        else if (args.is("--camera"))
            cameraGiven = args.camera(options.eye, options.center, options.up);
        else if (args.is("--home"))
            homeGiven = true;
        else if (args.is("-O"))
            args.text(options.readerOptions, "an osgDB options string");
        else if (args.is("--frames"))
            args.wholeNumber(options.frames, 1u, RenderOptions::maxFrames);
        else if (args.is("--frame-time"))
            args.number(options.frameTime, 0.0, cli::noUpperBound, "seconds >= 0");
        else if (args.is("--gl"))
        {
            std::string version;
            if (args.text(version, "MAJOR.MINOR, e.g. 4.5"))
            {
                if (isGLVersion(version))
                    options.glVersion = version;
                else
                    args.reject(version, "expected MAJOR.MINOR, e.g. 4.5");
            }
        }
        else if (args.is("--strict"))
            options.strict = true;
        else
            args.sceneFile(options.sceneFile);
    }
    if (args.failed())
    {
        error = args.error();
        return ParseResult::Invalid;
    }
    options.homeCamera = !cameraGiven;
    if (!cli::checkSceneAndCamera(options.sceneFile, cameraGiven, homeGiven, error))
        return ParseResult::Invalid;
    return ParseResult::Run;
}

std::string renderUsage()
{
    std::ostringstream text;
    text << "Usage: osgrt-render FILE [-o out.exr] [--png preview.png] [--size WxH]\n"
            "                    [--camera ex,ey,ez,cx,cy,cz,ux,uy,uz | --home] [-O \"options\"]\n"
            "                    [--frames N] [--frame-time S] [--gl MAJOR.MINOR] [--strict]\n"
            "                    [--backend auto|osmesa|egl]\n"
            "\n"
            "Renders FILE (anything osgDB reads, pseudo-loaders included) offscreen through\n"
            "OSMesa or EGL as osgviewer would show it, and writes the float RGBA framebuffer.\n"
            "\n"
            "  -o FILE       write the float image (format from the extension, e.g. .exr)\n"
            "  --png FILE    write an 8-bit preview, values clamped to [0,1]\n"
            "  --size WxH    image size in pixels, each in "
         << RenderOptions::minImageSize << ".." << RenderOptions::maxImageSize
         << " (default 640x480)\n"
            "  --camera ...  look from eye to centre with the given up vector\n"
            "  --home        the TrackballManipulator's home view, as osgviewer starts (default)\n"
            "  -O OPTIONS    osgDB::ReaderWriter::Options string for loading FILE\n"
            "  --frames N    frames to render before reading back, 1.."
         << RenderOptions::maxFrames
         << " (default 1)\n"
            "  --frame-time S  render frame k (from 0) at simulation time k * S seconds, so\n"
            "                animations are where they are at (N - 1) * S (default: the clock)\n"
            "  --gl M.m      OpenGL compatibility-profile version to ask for (default 4.5)\n"
            "  --strict      exit 8 if OSG detected any OpenGL error (outputs are still written)\n"
            "  --backend B   osmesa (libOSMesa), egl (a GPU, else Mesa's surfaceless platform)\n"
            "                or auto (default, or $OSGRT_BACKEND): egl on a GPU, else osmesa\n"
            "                where libOSMesa exists, else egl\n"
            "  --version     print the version and exit\n"
            "  -h, --help    print this help and exit\n"
            "\n"
            "Exit status: 0 ok, 2 bad command line, 3 scene file not found, 4 scene unreadable\n"
            "or empty, 5 no OpenGL context of the requested version and profile, 6 read-back "
            "failed, 7 writing an output failed,\n"
            "8 OpenGL errors with --strict.\n";
    return text.str();
}

} // namespace osgrt
