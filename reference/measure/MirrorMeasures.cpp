#include "MirrorMeasures.h"

#include <cmath>
#include <sstream>

namespace osgrt::reference
{

ErrorMetrics mirrorError(const FloatImage& image, const FloatImage& reference,
                         const FloatImage& mask)
{
    ComparisonRegion region;
    region.pixelMask = maskFromImage(mask, false);
    return measureDifference(image, reference, region, 0.01);
}

FrameChange meanFrameChange(const std::vector<FloatImage>& frames,
                            const std::vector<FloatImage>& regions)
{
    FrameChange change;
    double sum = 0.0;
    const std::vector<int> colour{0, 1, 2};
    for (std::size_t i = 0; i + 1 < frames.size(); ++i)
        for (int row = 0; row < frames[i].height(); ++row)
            for (int x = 0; x < frames[i].width(); ++x)
            {
                if (!inMask(regions[i], x, row) || !inMask(regions[i + 1], x, row)) continue;
                const double e = pixelError(frames[i + 1], frames[i], x, row, colour);
                if (!std::isfinite(e))
                {
                    ++change.nonFinite;
                    continue;
                }
                sum += e;
                ++change.pixelPairs;
            }
    change.meanChange = change.pixelPairs ? sum / double(change.pixelPairs) : 0.0;
    return change;
}

FloatImage differenceImage(const FloatImage& a, const FloatImage& b)
{
    FloatImage difference(a.width(), a.height(), rgbaChannelNames());
    for (int row = 0; row < a.height(); ++row)
        for (int x = 0; x < a.width(); ++x)
            for (int c = 0; c < 3; ++c)
                difference.at(x, row, c) = a.at(x, row, c) - b.at(x, row, c);
    return difference;
}

std::string describeError(const ErrorMetrics& metrics)
{
    std::ostringstream text;
    text << "pixels " << metrics.pixels << " rmse " << metrics.rmse << " p99 " << metrics.p99Abs;
    if (metrics.nonFinitePixels) text << " non-finite " << metrics.nonFinitePixels;
    return text.str();
}

} // namespace osgrt::reference
