// masked_difference_check: compares an image with another image (or with one solid colour)
// separately inside and outside a mask, e.g. the mirror mask osgrt-reference writes.
//
//   masked_difference_check A.exr (B.exr | --solid r,g,b | --blend PASS1.exr REFLECTION.exr |
//       --blend-solid PASS1.exr r,g,b,k) --mask M.exr [--erode N] [--threshold t]
//       [--inside-at-least f] [--inside-at-most f] [--outside-at-most f] [--list N]
//
// --blend compares with what pass 2 of the fixed-lighting modes should give over a pass-1
// image: (1 - A) PASS1 + A RGB of osgrt-reference's --reflection image
// (docs/shading-model.md §8). --blend-solid blends one colour with one k instead, e.g. what a
// mirror reflecting only the clear colour would show.
//
// A pixel "differs" when its error e = max |A - B| over R, G, B (reference/image/ImageMetrics.h,
// as osgrt-diff measures it) exceeds t (default 0.01). --erode N drops
// the pixels within N pixels of the mask's border from both regions: the mask comes from a ray
// tracer whose silhouettes may fall one pixel off the rasterizer's. Prints the counts and
// fractions (--list: the first N differing pixels of each region), exits 0 when every given bound
// holds, 1 when one fails, 2 on a usage error.

#include "image/ExrFile.h"
#include "image/FloatImage.h"
#include "image/ImageMetrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

using osgrt::reference::FloatImage;

namespace
{

struct Arguments
{
    std::string a, b, mask, blendPass1, blendReflection;
    bool solid = false;
    float colour[3] = {0, 0, 0};
    bool blendSolid = false;
    float blendColour[4] = {0, 0, 0, 0};
    int erode = 0;
    int list = 0;
    float threshold = 0.01f;
    float insideAtLeast = -1, insideAtMost = -1, outsideAtMost = -1;
};

bool parse(int argc, char** argv, Arguments& args)
{
    std::vector<std::string> positional;
    for (int i = 1; i < argc; ++i)
    {
        std::string arg = argv[i];
        auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        const char* value = nullptr;
        if (arg == "--solid" && (value = next()))
            args.solid = std::sscanf(value, "%f,%f,%f", &args.colour[0], &args.colour[1],
                                     &args.colour[2]) == 3;
        else if (arg == "--blend" && i + 2 < argc)
        {
            args.blendPass1 = argv[++i];
            args.blendReflection = argv[++i];
        }
        else if (arg == "--blend-solid" && i + 2 < argc)
        {
            args.blendPass1 = argv[++i];
            args.blendSolid =
                std::sscanf(argv[++i], "%f,%f,%f,%f", &args.blendColour[0], &args.blendColour[1],
                            &args.blendColour[2], &args.blendColour[3]) == 4;
            if (!args.blendSolid) return false;
        }
        else if (arg == "--mask" && (value = next()))
            args.mask = value;
        else if (arg == "--list" && (value = next()))
            args.list = std::atoi(value);
        else if (arg == "--erode" && (value = next()))
            args.erode = std::atoi(value);
        else if (arg == "--threshold" && (value = next()))
            args.threshold = std::strtof(value, nullptr);
        else if (arg == "--inside-at-least" && (value = next()))
            args.insideAtLeast = std::strtof(value, nullptr);
        else if (arg == "--inside-at-most" && (value = next()))
            args.insideAtMost = std::strtof(value, nullptr);
        else if (arg == "--outside-at-most" && (value = next()))
            args.outsideAtMost = std::strtof(value, nullptr);
        else if (!arg.empty() && arg[0] != '-')
            positional.push_back(arg);
        else
            return false;
    }
    if (positional.empty() || args.mask.empty()) return false;
    args.a = positional[0];
    const bool blend = !args.blendPass1.empty();
    if (args.solid + blend > 1) return false;
    if (args.solid || blend) return positional.size() == 1;
    if (positional.size() != 2) return false;
    args.b = positional[1];
    return true;
}

/// (1 - A) pass1 + A RGB of the reflection image (or of the solid colour r,g,b,A), into `out`.
bool blendedImage(const Arguments& args, FloatImage& out, std::string& error)
{
    FloatImage pass1, reflection;
    if (!osgrt::reference::readRgbaExr(args.blendPass1, pass1, error)) return false;
    if (args.blendSolid)
    {
        reflection = osgrt::reference::solidImage(pass1.width(), pass1.height(), args.blendColour);
        for (int y = 0; y < reflection.height(); ++y)
            for (int x = 0; x < reflection.width(); ++x)
                reflection.at(x, y, 3) = args.blendColour[3];
    }
    else if (!osgrt::reference::readRgbaExr(args.blendReflection, reflection, error))
        return false;
    if (pass1.width() != reflection.width() || pass1.height() != reflection.height())
    {
        error = "--blend images differ in size";
        return false;
    }
    out = pass1;
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x)
        {
            const float alpha = reflection.at(x, y, 3);
            for (int c = 0; c < 3; ++c)
                out.at(x, y, c) =
                    (1.0f - alpha) * pass1.at(x, y, c) + alpha * reflection.at(x, y, c);
        }
    return true;
}

/// 1 inside the mask, 0 outside, -1 within `erode` pixels of a pixel of the other region.
std::vector<int> regions(const FloatImage& mask, int erode)
{
    const int w = mask.width(), h = mask.height();
    std::vector<int> region(std::size_t(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
        {
            const bool inside = osgrt::reference::inMask(mask, x, y);
            bool border = false;
            for (int dy = -erode; dy <= erode && !border; ++dy)
                for (int dx = -erode; dx <= erode && !border; ++dx)
                {
                    const int nx = std::clamp(x + dx, 0, w - 1), ny = std::clamp(y + dy, 0, h - 1);
                    border = osgrt::reference::inMask(mask, nx, ny) != inside;
                }
            region[std::size_t(y) * w + x] = border ? -1 : (inside ? 1 : 0);
        }
    return region;
}

} // namespace

int main(int argc, char** argv)
{
    Arguments args;
    if (!parse(argc, argv, args))
    {
        std::cerr << "usage: masked_difference_check A.exr (B.exr | --solid r,g,b | --blend "
                     "PASS1.exr REFLECTION.exr | --blend-solid PASS1.exr r,g,b,k) --mask M.exr "
                     "[--erode N] [--threshold t] [--inside-at-least f] [--inside-at-most f] "
                     "[--outside-at-most f]\n";
        return 2;
    }
    FloatImage a, b, mask;
    std::string error;
    if (!osgrt::reference::readRgbaExr(args.a, a, error) ||
        (!args.b.empty() && !osgrt::reference::readRgbaExr(args.b, b, error)) ||
        !osgrt::reference::readExr(args.mask, {{"R", 0.0f}}, mask, error))
    {
        std::cerr << "masked_difference_check: " << error << "\n";
        return 2;
    }
    if (!args.blendPass1.empty() && !blendedImage(args, b, error))
    {
        std::cerr << "masked_difference_check: " << error << "\n";
        return 2;
    }
    if (mask.width() != a.width() || mask.height() != a.height() ||
        (!args.solid && (b.width() != a.width() || b.height() != a.height())))
    {
        std::cerr << "masked_difference_check: image sizes differ\n";
        return 2;
    }

    if (args.solid) b = osgrt::reference::solidImage(a.width(), a.height(), args.colour);
    const std::vector<int> region = regions(mask, args.erode);
    const std::vector<int> rgb{0, 1, 2};
    std::size_t count[2] = {0, 0}, differing[2] = {0, 0};
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
        {
            const int r = region[std::size_t(y) * a.width() + x];
            if (r < 0) continue;
            const double e = osgrt::reference::pixelError(a, b, x, y, rgb);
            ++count[r];
            if (e > args.threshold && differing[r]++ < std::size_t(args.list))
                std::cout << (r ? "inside" : "outside") << " (" << x << ", " << y
                          << " from the top) differs by " << e << "\n";
        }

    auto fraction = [&](int r) { return count[r] ? double(differing[r]) / count[r] : 0.0; };
    std::cout << "inside mask: " << differing[1] << " of " << count[1] << " pixels differ by > "
              << args.threshold << " (" << fraction(1) << ")\n"
              << "outside mask: " << differing[0] << " of " << count[0] << " (" << fraction(0)
              << ")\n";
    bool ok = count[1] > 0;
    if (!ok) std::cout << "FAIL: the mask is empty after erosion\n";
    if (args.insideAtLeast >= 0 && fraction(1) < args.insideAtLeast)
    {
        std::cout << "FAIL: inside fraction below " << args.insideAtLeast << "\n";
        ok = false;
    }
    if (args.insideAtMost >= 0 && fraction(1) > args.insideAtMost)
    {
        std::cout << "FAIL: inside fraction above " << args.insideAtMost << "\n";
        ok = false;
    }
    if (args.outsideAtMost >= 0 && fraction(0) > args.outsideAtMost)
    {
        std::cout << "FAIL: outside fraction above " << args.outsideAtMost << "\n";
        ok = false;
    }
    return ok ? 0 : 1;
}
