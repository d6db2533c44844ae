#include "SideBySide.h"

#include <algorithm>

namespace osgrt::bench
{

bool measureSideBySide(const RenderRequest& request, const std::string& options,
                       const std::string& other, SideBySide& result, std::string& error)
{
    const std::vector<RenderResult> renders =
        renderAlternating(request, {options, options + " " + other});
    for (const RenderResult& render : renders)
        if (!render.ok)
        {
            error = render.error;
            return false;
        }
    std::vector<double> first, second, ratios;
    const std::size_t rounds = std::min(renders[0].gpuTimes.size(), renders[1].gpuTimes.size());
    for (std::size_t i = 0; i < rounds; ++i)
    {
        first.push_back(renders[0].gpuTimes[i].reflectionPassMs);
        second.push_back(renders[1].gpuTimes[i].reflectionPassMs);
        if (first.back() > 0.0) ratios.push_back(second.back() / first.back());
    }
    result.passMs = spreadOf(first);
    result.otherPassMs = spreadOf(second);
    result.ratio = spreadOf(ratios);
    return true;
}

} // namespace osgrt::bench
