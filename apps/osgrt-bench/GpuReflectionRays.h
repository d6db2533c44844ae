#ifndef OSGRT_BENCH_GPUREFLECTIONRAYS_H
#define OSGRT_BENCH_GPUREFLECTIONRAYS_H

#include "AnchorRays.h"
#include "PixelTilePackets.h"

#include "image/FloatImage.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace osgrt::bench
{

/// The GPU's own first reflection rays, read back from the plugin's debug outputs, so that the
/// Embree anchor traces exactly the rays the reflection pass traced.
struct GpuReflectionRays
{
    /// One per pixel pass 2 wrote (alpha < 0 in the debug captures), row by row.
    std::vector<anchor::AnchorRay> rays;
    /// Each ray's pixel, for grouping neighbours into packets (PixelTilePackets.h).
    std::vector<RayPixel> pixels;
    /// The GPU's first hit of each of those rays (debug=first-hit).
    std::vector<anchor::AnchorHit> hits;
    /// Every ray the reflection traced for those pixels: minus the sum of alpha (the first ray
    /// of each pixel and each bounce).
    std::uint64_t tracedRays = 0;
};

/// origin, direction and firstHit: toFloatImage of the debug=reflection-origin,
/// debug=reflection-direction and debug=first-hit captures of the same view. False (error set)
/// when their sizes or their sets of written pixels differ.
bool readGpuReflectionRays(const reference::FloatImage& origin,
                           const reference::FloatImage& direction,
                           const reference::FloatImage& firstHit, GpuReflectionRays& rays,
                           std::string& error);

/// Fraction of `a`'s hits that are `b`'s under anchor::sameFirstHit (1 for no rays).
double firstHitAgreement(const std::vector<anchor::AnchorHit>& a,
                         const std::vector<anchor::AnchorHit>& b, double tieDistance);

} // namespace osgrt::bench

#endif
