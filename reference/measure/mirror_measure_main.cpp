// osgrt-mirror-measure: the texture level-of-detail measurements of docs/texture-lod.md, against
// osgrt-reference's supersampled images. See usage() for the three commands.

#include "CameraPath.h"
#include "MirrorMeasures.h"

#include "image/ExrFile.h"
#include "tracer/ViewerCamera.h"

#include "cli/ArgumentCursor.h"
#include "cli/CommandLineValues.h"

#include <osgDB/Options>
#include <osgDB/ReadFile>

#include <cctype>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace
{

using namespace osgrt::reference;

const char* const program = "osgrt-mirror-measure";

enum ExitCode
{
    EXIT_OK = 0,
    EXIT_USAGE = osgrt::cli::usageExitCode,
    EXIT_INPUT = 3
};

const char* const usageText =
    "Usage:\n"
    "  osgrt-mirror-measure error --image GL.exr --reference REF.exr --mirror MASK.exr\n"
    "                       --interior INTERIOR.exr\n"
    "      RMSE and p99 of GL against REF (R, G, B) over the interior mirror pixels and over\n"
    "      the whole mirror (masks as osgrt-reference --interior and --mask write them)\n"
    "  osgrt-mirror-measure flicker --frames N --image GL-PATTERN --reference REF-PATTERN\n"
    "                       --mirror MASK-PATTERN [--interior INTERIOR-PATTERN]\n"
    "      mean frame-to-frame change over the mirror pixels (in the masks of both frames)\n"
    "      of the GL frames and of the reference frames, their ratio, and the same change\n"
    "      of the error GL - reference (what GL changes that the reference does not); a\n"
    "      PATTERN holds one printf %d conversion (e.g. gl-%02d.exr), frames 0..N-1\n"
    "  osgrt-mirror-measure camera-path FILE (--home | --camera ex,ey,ez,cx,cy,cz,ux,uy,uz)\n"
    "                       [--size WxH] [--frames N] [--pixels-per-frame S] [-O options]\n"
    "      N cameras (default 16) panning so that the picture slides S pixels (default 0.25)\n"
    "      per frame, one --camera value a line, for osgrt-render and osgrt-reference\n"
    "\n"
    "Exit status: 0 ok, 2 bad command line, 3 an input is unreadable or of another size.\n";

int fail(int code, const std::string& message)
{
    std::cerr << program << ": " << message << std::endl;
    return code;
}

bool readSameSize(const std::string& path, const FloatImage* like, FloatImage& image,
                  std::string& error)
{
    if (!readRgbaExr(path, image, error)) return false;
    if (like && (image.width() != like->width() || image.height() != like->height()))
    {
        error = "'" + path + "' is " + std::to_string(image.width()) + "x" +
                std::to_string(image.height()) + ", not " + std::to_string(like->width()) + "x" +
                std::to_string(like->height());
        return false;
    }
    return true;
}

int runError(int argc, char** argv)
{
    osgrt::cli::ArgumentCursor args(argc, argv);
    std::string image, reference, mirror, interior;
    while (args.next())
    {
        if (args.is("--image"))
            args.text(image, "an OpenEXR file name");
        else if (args.is("--reference"))
            args.text(reference, "an OpenEXR file name");
        else if (args.is("--mirror"))
            args.text(mirror, "an OpenEXR file name");
        else if (args.is("--interior"))
            args.text(interior, "an OpenEXR file name");
        else
            args.unknownOption();
    }
    if (args.failed()) return osgrt::cli::reportUsageError(program, args.error());
    if (image.empty() || reference.empty() || mirror.empty() || interior.empty())
        return osgrt::cli::reportUsageError(
            program, "error needs --image, --reference, --mirror and --interior");

    FloatImage gl, ref, mirrorMask, interiorMask;
    std::string error;
    if (!readSameSize(reference, nullptr, ref, error) || !readSameSize(image, &ref, gl, error) ||
        !readSameSize(mirror, &ref, mirrorMask, error) ||
        !readSameSize(interior, &ref, interiorMask, error))
        return fail(EXIT_INPUT, error);
    std::cout << "interior mirror: " << describeError(mirrorError(gl, ref, interiorMask)) << "\n"
              << "whole mirror: " << describeError(mirrorError(gl, ref, mirrorMask)) << std::endl;
    return EXIT_OK;
}

/// PATTERN with frame number i; false when it does not hold exactly one %d-like conversion.
bool framePath(const std::string& pattern, int i, std::string& path)
{
    int conversions = 0;
    for (std::size_t p = 0; p < pattern.size(); ++p)
        if (pattern[p] == '%')
        {
            std::size_t q = p + 1;
            while (q < pattern.size() && (std::isdigit((unsigned char)pattern[q])))
                ++q;
            if (q >= pattern.size() || pattern[q] != 'd') return false;
            ++conversions;
            p = q;
        }
    if (conversions != 1) return false;
    char text[4096];
    if (std::snprintf(text, sizeof text, pattern.c_str(), i) >= int(sizeof text)) return false;
    path = text;
    return true;
}

bool readSequence(const std::string& pattern, int frames, const FloatImage* like,
                  std::vector<FloatImage>& images, std::string& error)
{
    for (int i = 0; i < frames; ++i)
    {
        std::string path;
        if (!framePath(pattern, i, path))
        {
            error = "'" + pattern + "' is not a file name pattern with one %d";
            return false;
        }
        FloatImage image;
        if (!readSameSize(path, like ? like : (images.empty() ? nullptr : &images[0]), image,
                          error))
            return false;
        images.push_back(std::move(image));
    }
    return true;
}

void printFlicker(const char* region, const std::vector<FloatImage>& glFrames,
                  const std::vector<FloatImage>& referenceFrames,
                  const std::vector<FloatImage>& regions)
{
    const FrameChange gl = meanFrameChange(glFrames, regions);
    const FrameChange reference = meanFrameChange(referenceFrames, regions);
    std::vector<FloatImage> errors;
    for (std::size_t i = 0; i < glFrames.size(); ++i)
        errors.push_back(differenceImage(glFrames[i], referenceFrames[i]));
    const FrameChange error = meanFrameChange(errors, regions);
    std::cout << region << ": gl " << gl.meanChange << " reference " << reference.meanChange
              << " ratio "
              << (reference.meanChange > 0.0 ? gl.meanChange / reference.meanChange : 0.0)
              << " error-change " << error.meanChange << " (" << gl.pixelPairs << " pixel pairs";
    if (gl.nonFinite || reference.nonFinite)
        std::cout << ", non-finite " << gl.nonFinite << " gl, " << reference.nonFinite
                  << " reference";
    std::cout << ")" << std::endl;
}

int runFlicker(int argc, char** argv)
{
    osgrt::cli::ArgumentCursor args(argc, argv);
    std::string image, reference, mirror, interior;
    int frames = 0;
    while (args.next())
    {
        if (args.is("--image"))
            args.text(image, "a file name pattern, e.g. gl-%02d.exr");
        else if (args.is("--reference"))
            args.text(reference, "a file name pattern");
        else if (args.is("--mirror"))
            args.text(mirror, "a file name pattern");
        else if (args.is("--interior"))
            args.text(interior, "a file name pattern");
        else if (args.is("--frames"))
            args.wholeNumber(frames, 2, 100000);
        else
            args.unknownOption();
    }
    if (args.failed()) return osgrt::cli::reportUsageError(program, args.error());
    if (image.empty() || reference.empty() || mirror.empty() || frames < 2)
        return osgrt::cli::reportUsageError(
            program, "flicker needs --frames (2 or more), --image, --reference and --mirror");

    std::vector<FloatImage> gl, ref, mirrors, interiors;
    std::string error;
    if (!readSequence(reference, frames, nullptr, ref, error) ||
        !readSequence(image, frames, &ref[0], gl, error) ||
        !readSequence(mirror, frames, &ref[0], mirrors, error) ||
        (!interior.empty() && !readSequence(interior, frames, &ref[0], interiors, error)))
        return fail(EXIT_INPUT, error);
    std::cout << "mean frame-to-frame change over " << frames - 1 << " pairs" << std::endl;
    printFlicker("whole mirror", gl, ref, mirrors);
    if (!interiors.empty()) printFlicker("interior mirror", gl, ref, interiors);
    return EXIT_OK;
}

int runCameraPath(int argc, char** argv)
{
    osgrt::cli::ArgumentCursor args(argc, argv);
    std::string sceneFile, readerOptions;
    CameraRequest request;
    bool cameraGiven = false, homeGiven = false;
    int frames = 16;
    double pixelsPerFrame = 0.25;
    while (args.next())
    {
        if (args.is("--size"))
            args.imageSize(request.width, request.height, 1, 16384);
        else if (args.is("--camera"))
            cameraGiven = args.camera(request.eye, request.center, request.up);
        else if (args.is("--home"))
            homeGiven = true;
        else if (args.is("--frames"))
            args.wholeNumber(frames, 1, 100000);
        else if (args.is("--pixels-per-frame"))
            args.number(pixelsPerFrame, -1000.0, 1000.0, "pixels, -1000..1000");
        else if (args.is("-O"))
            args.text(readerOptions, "an osgDB options string");
        else
            args.sceneFile(sceneFile);
    }
    std::string error;
    if (args.failed()) return osgrt::cli::reportUsageError(program, args.error());
    if (!osgrt::cli::checkSceneAndCamera(sceneFile, cameraGiven, homeGiven, error))
        return osgrt::cli::reportUsageError(program, error);
    request.home = !cameraGiven;

    osg::ref_ptr<osgDB::Options> options = new osgDB::Options(readerOptions);
    osg::ref_ptr<osg::Node> scene = osgDB::readRefNodeFile(sceneFile, options.get());
    if (!scene) return fail(EXIT_INPUT, "cannot read a scene from '" + sceneFile + "'");
    ViewerCamera camera;
    if (!ViewerCamera::create(*scene, request, camera, error)) return fail(EXIT_INPUT, error);

    // The centre's distance changes nothing in the view; the bound's keeps the numbers readable.
    double distance = cameraGiven ? (request.center - request.eye).length()
                                  : (scene->getBound().center() - camera.eyePosition()).length();
    if (!(distance > 0.0)) distance = 1.0;
    for (const LookAt& look : panPath(camera, distance, frames, pixelsPerFrame))
    {
        const osg::Vec3d* vectors[] = {&look.eye, &look.center, &look.up};
        std::string line;
        char number[40];
        for (const osg::Vec3d* vector : vectors)
            for (int c = 0; c < 3; ++c)
            {
                std::snprintf(number, sizeof number, "%.17g", (*vector)[c]);
                line += (line.empty() ? "" : ",") + std::string(number);
            }
        std::cout << line << "\n";
    }
    return EXIT_OK;
}

} // namespace

int main(int argc, char** argv)
{
    const std::string command = argc > 1 ? argv[1] : "";
    if (command == "-h" || command == "--help")
    {
        std::cout << usageText;
        return EXIT_OK;
    }
    // Each command reads its own options, from the argument after its name.
    if (command == "error") return runError(argc - 1, argv + 1);
    if (command == "flicker") return runFlicker(argc - 1, argv + 1);
    if (command == "camera-path") return runCameraPath(argc - 1, argv + 1);
    return osgrt::cli::reportUsageError(
        program, command.empty()
                     ? "no command given: expected error, flicker or camera-path"
                     : "unknown command '" + command + "': expected error, flicker or camera-path");
}
