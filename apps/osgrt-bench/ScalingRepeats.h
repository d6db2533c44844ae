#ifndef OSGRT_BENCH_SCALINGREPEATS_H
#define OSGRT_BENCH_SCALINGREPEATS_H

#include "Spread.h"

#include <cstdint>
#include <vector>

namespace osgrt::bench
{

/// One repetition of a scaling row's measurement (--repeat): the medians of one timed render's
/// frames, and the Embree anchor's rates on the same rays traced right after it (0: no Embree
/// in this build).
struct ScalingRepetition
{
    double frameMs = 0.0;
    double passMs = 0.0;
    double embreeRaysPerSecond = 0.0;  ///< rtcIntersect1
    double embree8RaysPerSecond = 0.0; ///< rtcIntersect8
};

/// A row's repetitions reduced to median, min and max. A shared machine's load drifts during a
/// run; the repetitions interleave the GPU and Embree, so each ratio is formed within one
/// repetition, of measurements taken moments apart, and only then reduced.
struct ScalingRepeatSummary
{
    unsigned repeats = 0;
    Spread frameMs;
    Spread passMs;
    Spread gpuRaysPerSecond; ///< reflectionRays over each repetition's pass time
    Spread embreeRaysPerSecond;
    Spread embree8RaysPerSecond;
    Spread gpuOverEmbree;  ///< per repetition, then reduced; 0 without Embree
    Spread gpuOverEmbree8; ///< the same against the packets
};

/// Reduces `repetitions` of a row whose GPU traced `reflectionRays` per frame. A ratio takes
/// only the repetitions where both its rates are above 0 (all zero if none are).
ScalingRepeatSummary summariseRepetitions(const std::vector<ScalingRepetition>& repetitions,
                                          std::uint64_t reflectionRays);

} // namespace osgrt::bench

#endif
