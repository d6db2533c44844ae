#include "RenderOptions.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace osgrt
{

namespace
{

// Digits only: strtol alone would also take signs and leading blanks.
bool parseInteger(const std::string& text, long& value)
{
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
    char* end = nullptr;
    errno = 0;
    value = std::strtol(text.c_str(), &end, 10);
    return errno == 0 && end && *end == '\0';
}

bool parseNumber(const std::string& text, double& value)
{
    if (text.empty()) return false;
    char* end = nullptr;
    errno = 0;
    value = std::strtod(text.c_str(), &end);
    return errno == 0 && end && *end == '\0' && std::isfinite(value);
}

std::vector<std::string> split(const std::string& text, char separator)
{
    std::vector<std::string> parts;
    std::string::size_type start = 0;
    for (;;)
    {
        const std::string::size_type at = text.find(separator, start);
        parts.push_back(
            text.substr(start, at == std::string::npos ? std::string::npos : at - start));
        if (at == std::string::npos) return parts;
        start = at + 1;
    }
}

bool parseSize(const std::string& text, RenderOptions& options, std::string& error)
{
    const std::vector<std::string> parts = split(text, 'x');
    long width = 0, height = 0;
    if (parts.size() != 2 || !parseInteger(parts[0], width) || !parseInteger(parts[1], height))
    {
        error = "bad --size '" + text + "': expected WIDTHxHEIGHT in pixels, e.g. 640x480";
        return false;
    }
    if (width < RenderOptions::minImageSize || width > RenderOptions::maxImageSize ||
        height < RenderOptions::minImageSize || height > RenderOptions::maxImageSize)
    {
        std::ostringstream message;
        message << "bad --size '" << text << "': width and height must each be in "
                << RenderOptions::minImageSize << ".." << RenderOptions::maxImageSize;
        error = message.str();
        return false;
    }
    options.width = int(width);
    options.height = int(height);
    return true;
}

bool parseCamera(const std::string& text, RenderOptions& options, std::string& error)
{
    const std::vector<std::string> parts = split(text, ',');
    double values[9];
    bool numeric = parts.size() == 9;
    for (size_t i = 0; numeric && i < parts.size(); ++i)
        numeric = parseNumber(parts[i], values[i]);
    if (!numeric)
    {
        error = "bad --camera '" + text +
                "': expected 9 comma-separated numbers ex,ey,ez,cx,cy,cz,ux,uy,uz "
                "(eye, centre, up)";
        return false;
    }
    options.eye.set(values[0], values[1], values[2]);
    options.center.set(values[3], values[4], values[5]);
    options.up.set(values[6], values[7], values[8]);

    const osg::Vec3d look = options.center - options.eye;
    if (look.length() == 0.0)
    {
        error = "bad --camera '" + text + "': eye and centre are the same point";
        return false;
    }
    osg::Vec3d lookDirection = look, upDirection = options.up;
    lookDirection.normalize();
    if (upDirection.normalize() == 0.0 || (lookDirection ^ upDirection).length() < 1e-9)
    {
        error =
            "bad --camera '" + text + "': the up vector is zero or parallel to the view direction";
        return false;
    }
    options.homeCamera = false;
    return true;
}

bool parseFrames(const std::string& text, RenderOptions& options, std::string& error)
{
    long frames = 0;
    if (!parseInteger(text, frames) || frames < 1 || frames > long(RenderOptions::maxFrames))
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
    const std::vector<std::string> parts = split(text, '.');
    long major = 0, minor = 0;
    if (parts.size() != 2 || !parseInteger(parts[0], major) || !parseInteger(parts[1], minor) ||
        major < 1)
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
        else if (argument == "--gl")
        {
            if (!value(text) || !parseGLVersion(text, options, error)) return ParseResult::Invalid;
        }
        else if (argument == "--strict")
        {
            options.strict = true;
        }
        else if (argument.size() > 1 && argument[0] == '-')
        {
            error = "unknown option '" + argument + "'";
            return ParseResult::Invalid;
        }
        else if (options.sceneFile.empty())
        {
            options.sceneFile = argument;
        }
        else
        {
            error = "more than one scene file given ('" + options.sceneFile + "' and '" + argument +
                    "')";
            return ParseResult::Invalid;
        }
    }

    if (cameraGiven && homeGiven)
    {
        error = "--camera and --home exclude each other";
        return ParseResult::Invalid;
    }
    if (options.sceneFile.empty())
    {
        error = "no scene FILE given";
        return ParseResult::Invalid;
    }
    return ParseResult::Run;
}

std::string renderUsage()
{
    std::ostringstream text;
    text << "Usage: osgrt-render FILE [-o out.exr] [--png preview.png] [--size WxH]\n"
            "                    [--camera ex,ey,ez,cx,cy,cz,ux,uy,uz | --home] [-O \"options\"]\n"
            "                    [--frames N] [--gl MAJOR.MINOR] [--strict]\n"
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
            "  --gl M.m      OpenGL compatibility-profile version to ask OSMesa for (default 4.5)\n"
            "  --strict      exit 8 if OSG detected any OpenGL error (outputs are still written)\n"
            "\n"
            "Exit status: 0 ok, 2 bad command line, 3 scene file not found, 4 scene unreadable\n"
            "or empty, 5 no OpenGL context, 6 read-back failed, 7 writing an output failed,\n"
            "8 OpenGL errors with --strict.\n";
    return text.str();
}

} // namespace osgrt
