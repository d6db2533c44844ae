#include "RenderOptions.h"

#include "cli/CommandLineValues.h"

#include <sstream>
#include <vector>

namespace osgrt
{

namespace
{

bool parseSize(const std::string& text, RenderOptions& options, std::string& error)
{
    return cli::parseImageSize(text, RenderOptions::minImageSize, RenderOptions::maxImageSize,
                               options.width, options.height, error);
}

bool parseCamera(const std::string& text, RenderOptions& options, std::string& error)
{
    if (!cli::parseCameraVectors(text, options.eye, options.center, options.up, error))
        return false;
    options.homeCamera = false;
    return true;
}

bool parseFrames(const std::string& text, RenderOptions& options, std::string& error)
{
    long frames = 0;
    if (!cli::parseWholeNumber(text, frames) || frames < 1 ||
        frames > long(RenderOptions::maxFrames))
    {
        std::ostringstream message;
        message << "bad --frames '" << text << "': expected a whole number in 1.."
                << RenderOptions::maxFrames;
        error = message.str();
        return false;
    }
    options.frames = (unsigned int)frames;
    return true;
}

bool parseGLVersion(const std::string& text, RenderOptions& options, std::string& error)
{
    const std::vector<std::string> parts = cli::split(text, '.');
    long major = 0, minor = 0;
    if (parts.size() != 2 || !cli::parseWholeNumber(parts[0], major) ||
        !cli::parseWholeNumber(parts[1], minor) || major < 1)
    {
        error = "bad --gl '" + text + "': expected MAJOR.MINOR, e.g. 4.5";
        return false;
    }
    options.glVersion = text;
    return true;
}

} // namespace

ParseResult parseRenderOptions(int argc, char** argv, RenderOptions& options, std::string& error)
{
    bool cameraGiven = false, homeGiven = false;
    for (int i = 1; i < argc; ++i)
    {
        const std::string argument = argv[i];
        auto value = [&](std::string& into)
        {
            if (i + 1 >= argc)
            {
                error = "option " + argument + " needs a value";
                return false;
            }
            into = argv[++i];
            return true;
        };
        std::string text;

        if (argument == "-h" || argument == "--help") return ParseResult::ShowHelp;
        if (argument == "-o")
        {
            if (!value(options.outputFile)) return ParseResult::Invalid;
        }
        else if (argument == "--png")
        {
            if (!value(options.previewFile)) return ParseResult::Invalid;
        }
        else if (argument == "--size")
        {
            if (!value(text) || !parseSize(text, options, error)) return ParseResult::Invalid;
        }
        else if (argument == "--camera")
        {
            if (!value(text) || !parseCamera(text, options, error)) return ParseResult::Invalid;
            cameraGiven = true;
        }
        else if (argument == "--home")
        {
            homeGiven = true;
        }
        else if (argument == "-O")
        {
            if (!value(options.readerOptions)) return ParseResult::Invalid;
        }
        else if (argument == "--frames")
        {
            if (!value(text) || !parseFrames(text, options, error)) return ParseResult::Invalid;
        }
        else if (argument == "--frame-time")
        {
            if (!value(text)) return ParseResult::Invalid;
            if (!cli::parseFiniteNumber(text, options.frameTime) || options.frameTime < 0.0)
            {
                error = "bad --frame-time '" + text + "': expected seconds >= 0";
                return ParseResult::Invalid;
            }
        }
        else if (argument == "--gl")
        {
            if (!value(text) || !parseGLVersion(text, options, error)) return ParseResult::Invalid;
        }
        else if (argument == "--strict")
        {
            options.strict = true;
        }
        else if (!cli::takeSceneArgument(argument, options.sceneFile, error))
        {
            return ParseResult::Invalid;
        }
    }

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
            "\n"
            "Renders FILE (anything osgDB reads, pseudo-loaders included) offscreen through\n"
            "OSMesa as osgviewer would show it, and writes the float RGBA framebuffer.\n"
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
            "  --gl M.m      OpenGL compatibility-profile version to ask OSMesa for (default 4.5)\n"
            "  --strict      exit 8 if OSG detected any OpenGL error (outputs are still written)\n"
            "\n"
            "Exit status: 0 ok, 2 bad command line, 3 scene file not found, 4 scene unreadable\n"
            "or empty, 5 no OpenGL context, 6 read-back failed, 7 writing an output failed,\n"
            "8 OpenGL errors with --strict.\n";
    return text.str();
}

} // namespace osgrt
