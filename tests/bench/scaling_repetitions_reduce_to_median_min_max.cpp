// osgrt-bench --scaling --repeat: a row's repetitions reduce to median, min and max of each
// repetition's value (ScalingRepeats.h). The GPU's rays/s of a repetition is the row's rays
// over that repetition's pass time; the GPU/Embree ratios are formed within each repetition and
// then reduced, which is not the ratio of the medians (the numbers below tell the two apart);
// a repetition without an Embree rate takes no part in the ratio; an even count's median is the
// mean of the middle two.
#include "ScalingRepeats.h"

#include "CollectTestSupport.h"

using namespace osgrt::bench;

namespace
{

void checkSpread(const char* what, const Spread& spread, double median, double min, double max)
{
    const double tolerance = 1e-9 * std::max(1.0, std::fabs(max));
    if (!(osgrt_test::near(spread.median, median, tolerance) &&
          osgrt_test::near(spread.min, min, tolerance) &&
          osgrt_test::near(spread.max, max, tolerance)))
        std::cerr << what << ": median " << spread.median << " min " << spread.min << " max "
                  << spread.max << ", expected " << median << " " << min << " " << max << std::endl;
    CHECK(osgrt_test::near(spread.median, median, tolerance));
    CHECK(osgrt_test::near(spread.min, min, tolerance));
    CHECK(osgrt_test::near(spread.max, max, tolerance));
}

ScalingRepetition repetition(double frameMs, double passMs, double embree, double embree8)
{
    ScalingRepetition r;
    r.frameMs = frameMs;
    r.passMs = passMs;
    r.embreeRaysPerSecond = embree;
    r.embree8RaysPerSecond = embree8;
    return r;
}

} // namespace

int main()
{
    // 1000 rays; passes of 1, 0.5 and 0.25 ms: 1, 2 and 4 M rays/s.
    {
        const std::vector<ScalingRepetition> reps = {repetition(3.0, 1.0, 2e6, 8e6),
                                                     repetition(1.0, 0.5, 1e6, 2e6),
                                                     repetition(2.0, 0.25, 16e6, 4e6)};
        const ScalingRepeatSummary s = summariseRepetitions(reps, 1000);
        CHECK_EQ(s.repeats, 3u);
        checkSpread("frame", s.frameMs, 2.0, 1.0, 3.0);
        checkSpread("pass", s.passMs, 0.5, 0.25, 1.0);
        checkSpread("gpu rays/s", s.gpuRaysPerSecond, 2e6, 1e6, 4e6);
        checkSpread("embree", s.embreeRaysPerSecond, 2e6, 1e6, 16e6);
        checkSpread("embree8", s.embree8RaysPerSecond, 4e6, 2e6, 8e6);
        // Per repetition 0.5, 2 and 0.25: median 0.5. The medians' ratio would be 1.
        checkSpread("gpu / embree", s.gpuOverEmbree, 0.5, 0.25, 2.0);
        // 0.125, 1 and 1: median 1. The medians' ratio would be 0.5.
        checkSpread("gpu / embree8", s.gpuOverEmbree8, 1.0, 0.125, 1.0);
    }
    // Two repetitions, the second without Embree: medians of two are their mean; the ratios
    // come from the first alone.
    {
        const std::vector<ScalingRepetition> reps = {repetition(4.0, 2.0, 1e6, 0.0),
                                                     repetition(6.0, 1.0, 0.0, 0.0)};
        const ScalingRepeatSummary s = summariseRepetitions(reps, 2000);
        CHECK_EQ(s.repeats, 2u);
        checkSpread("frame", s.frameMs, 5.0, 4.0, 6.0);
        checkSpread("pass", s.passMs, 1.5, 1.0, 2.0);
        checkSpread("gpu rays/s", s.gpuRaysPerSecond, 1.5e6, 1e6, 2e6);
        checkSpread("gpu / embree", s.gpuOverEmbree, 1.0, 1.0, 1.0);
        checkSpread("gpu / embree8", s.gpuOverEmbree8, 0.0, 0.0, 0.0);
    }
    // No repetition (every render failed): all zero.
    {
        const ScalingRepeatSummary s = summariseRepetitions({}, 1000);
        CHECK_EQ(s.repeats, 0u);
        checkSpread("gpu rays/s", s.gpuRaysPerSecond, 0.0, 0.0, 0.0);
        checkSpread("gpu / embree", s.gpuOverEmbree, 0.0, 0.0, 0.0);
    }
    return osgrt_test::finishChecks("scaling_repetitions_reduce_to_median_min_max");
}
