#include "Accuracy.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace osgrt::bench
{
namespace
{

constexpr double badPixelThreshold = 0.01;

bool isMirror(const reference::FloatImage& mask, int x, int row)
{
    return mask.at(x, row, 0) > 0.5f;
}

} // namespace

reference::FloatImage toFloatImage(const osg::Image& capture)
{
    const int width = capture.s(), height = capture.t();
    reference::FloatImage image(width, height, reference::rgbaChannelNames());
    for (int row = 0; row < height; ++row)
    {
        const float* source = reinterpret_cast<const float*>(capture.data(0, height - 1 - row));
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 4; ++c)
                image.at(x, row, c) = source[4 * x + c];
    }
    return image;
}

double FirstHitAgreement::hitDisagreementFraction() const
{
    return comparedPixels ? double(hitDisagreements) / double(comparedPixels) : 0.0;
}

double FirstHitAgreement::drawableDisagreementFraction() const
{
    return comparedPixels ? double(drawableDisagreements) / double(comparedPixels) : 0.0;
}

FirstHitAgreement compareFirstHits(const reference::FloatImage& gpuDebug,
                                   const reference::FloatImage& referenceHits,
                                   const reference::FloatImage& referenceMask)
{
    FirstHitAgreement agreement;
    std::vector<double> tErrors;
    for (int row = 0; row < gpuDebug.height(); ++row)
        for (int x = 0; x < gpuDebug.width(); ++x)
        {
            const float rays = -gpuDebug.at(x, row, 3);
            const bool gpuWrote = rays > 0.0f;
            const bool referenceReflects = isMirror(referenceMask, x, row);
            if (gpuWrote)
            {
                ++agreement.gpuMirrorPixels;
                agreement.gpuReflectionRays += std::uint64_t(std::lround(rays));
            }
            if (gpuWrote != referenceReflects)
            {
                ++(gpuWrote ? agreement.gpuOnlyPixels : agreement.referenceOnlyPixels);
                continue;
            }
            if (!gpuWrote) continue;
            ++agreement.comparedPixels;
            // Exact float comparisons: both hold small integers (or -1) exactly.
            const bool sameDrawable = gpuDebug.at(x, row, 0) == referenceHits.at(x, row, 0);
            const bool sameTriangle =
                sameDrawable && gpuDebug.at(x, row, 1) == referenceHits.at(x, row, 1);
            if (!sameDrawable) ++agreement.drawableDisagreements;
            if (!sameTriangle)
            {
                ++agreement.hitDisagreements;
                continue;
            }
            const double referenceT = referenceHits.at(x, row, 2);
            if (referenceT > 0.0)
                tErrors.push_back(std::abs(double(gpuDebug.at(x, row, 2)) - referenceT) /
                                  referenceT);
        }
    if (!tErrors.empty())
    {
        std::sort(tErrors.begin(), tErrors.end());
        agreement.tRelativeErrorMedian = tErrors[tErrors.size() / 2];
        agreement.tRelativeErrorMax = tErrors.back();
    }
    return agreement;
}

reference::ErrorMetrics mirrorImageError(const reference::FloatImage& gpuColour,
                                         const reference::FloatImage& referenceColour,
                                         const reference::FloatImage& referenceMask)
{
    reference::ComparisonRegion region;
    region.pixelMask = reference::maskFromImage(referenceMask, false);
    return reference::measureDifference(gpuColour, referenceColour, region, badPixelThreshold);
}

} // namespace osgrt::bench
