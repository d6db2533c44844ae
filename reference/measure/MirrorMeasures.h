#ifndef OSGRT_REFERENCE_MIRRORMEASURES_H
#define OSGRT_REFERENCE_MIRRORMEASURES_H

#include "image/FloatImage.h"
#include "image/ImageMetrics.h"

#include <cstddef>
#include <string>
#include <vector>

namespace osgrt::reference
{

/// An image's error against a (supersampled) reference over the mirror: R, G, B, the pixel error
/// of ImageMetrics.h, over the pixels of `mask` (channel 0 > 0.5, as osgrt-reference's --mask and
/// --interior write).
ErrorMetrics mirrorError(const FloatImage& image, const FloatImage& reference,
                         const FloatImage& mask);

/// The mean frame-to-frame change of a sequence over a region: the mean of
/// e = max over R, G, B of |frame[i+1] - frame[i]| (pixelError) over every consecutive pair and
/// every pixel in the region of both frames of the pair.
struct FrameChange
{
    double meanChange = 0.0;
    std::size_t pixelPairs = 0; ///< (pixel, pair) terms averaged
    std::size_t nonFinite = 0;  ///< terms with a NaN or infinite change (left out of the mean)
};

/// frames[i] and regions[i] (masks as above) are the same size; at least two frames.
FrameChange meanFrameChange(const std::vector<FloatImage>& frames,
                            const std::vector<FloatImage>& regions);

/// a - b in R, G, B (A = 0), for the frame-to-frame change of an error: the part of one
/// sequence's change that the other (the reference) does not have.
FloatImage differenceImage(const FloatImage& a, const FloatImage& b);

/// "pixels N rmse X p99 Y"
std::string describeError(const ErrorMetrics& metrics);

} // namespace osgrt::reference

#endif
