#include "ScalingRepeats.h"

namespace osgrt::bench
{

ScalingRepeatSummary summariseRepetitions(const std::vector<ScalingRepetition>& repetitions,
                                          std::uint64_t reflectionRays)
{
    std::vector<double> frame, pass, gpu, embree, embree8, overEmbree, overEmbree8;
    for (const ScalingRepetition& repetition : repetitions)
    {
        frame.push_back(repetition.frameMs);
        pass.push_back(repetition.passMs);
        const double rate =
            repetition.passMs > 0.0 ? double(reflectionRays) / (repetition.passMs * 1e-3) : 0.0;
        gpu.push_back(rate);
        embree.push_back(repetition.embreeRaysPerSecond);
        embree8.push_back(repetition.embree8RaysPerSecond);
        if (rate > 0.0 && repetition.embreeRaysPerSecond > 0.0)
            overEmbree.push_back(rate / repetition.embreeRaysPerSecond);
        if (rate > 0.0 && repetition.embree8RaysPerSecond > 0.0)
            overEmbree8.push_back(rate / repetition.embree8RaysPerSecond);
    }
    ScalingRepeatSummary summary;
    summary.repeats = unsigned(repetitions.size());
    summary.frameMs = spreadOf(frame);
    summary.passMs = spreadOf(pass);
    summary.gpuRaysPerSecond = spreadOf(gpu);
    summary.embreeRaysPerSecond = spreadOf(embree);
    summary.embree8RaysPerSecond = spreadOf(embree8);
    summary.gpuOverEmbree = spreadOf(overEmbree);
    summary.gpuOverEmbree8 = spreadOf(overEmbree8);
    return summary;
}

} // namespace osgrt::bench
