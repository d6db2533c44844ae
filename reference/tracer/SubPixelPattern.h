#ifndef OSGRT_REFERENCE_SUBPIXELPATTERN_H
#define OSGRT_REFERENCE_SUBPIXELPATTERN_H

#include <osg/Vec2d>

#include <string>

namespace osgrt::reference
{

/// Where the sub-samples of a supersampled pixel lie: N = n x n strata of the pixel square, one
/// sample in each, jittered uniformly inside its stratum. The jitter comes from a hash of
/// (column, row, sample index) with a fixed seed, not from a stateful generator, so a pixel's
/// samples do not depend on the order pixels are traced in, on the platform's standard library
/// or on the image size: the same command gives the same image everywhere. N = 1 is the pixel
/// centre, exactly the one sample of an unsupersampled render.
class SubPixelPattern
{
public:
    static constexpr int maxSamplesPerPixel = 1024;

    /// Whether `samplesPerPixel` is a square number in 1..maxSamplesPerPixel.
    static bool isValidCount(int samplesPerPixel);
    /// What isValidCount accepts, in words for an error message.
    static std::string validCountText();

    /// samplesPerPixel must satisfy isValidCount.
    explicit SubPixelPattern(int samplesPerPixel);

    int count() const { return _side * _side; }

    /// Sample `index` (0..count()-1) of pixel (column, row), as an offset in [0, 1)^2 from the
    /// pixel's top-left corner, x to the right and y down (the image's row direction): stratum
    /// (index mod n, index / n).
    osg::Vec2d offset(int column, int row, int index) const;

private:
    int _side;
};

} // namespace osgrt::reference

#endif
