#include "TraversalCounts.h"

#include <cmath>

namespace osgrt::bench
{

bool readTraversalCounts(const reference::FloatImage& capture, TraversalCounts& counts,
                         std::string& error)
{
    counts = TraversalCounts();
    // Doubles: a float sum over 10^6 pixels of counts in the hundreds would round.
    double steps = 0.0, fetches = 0.0, tests = 0.0;
    for (int row = 0; row < capture.height(); ++row)
        for (int x = 0; x < capture.width(); ++x)
        {
            const float alpha = capture.at(x, row, 3);
            if (alpha >= 0.0f) continue;
            counts.rays += std::uint64_t(std::lround(-alpha));
            steps += capture.at(x, row, 0);
            fetches += capture.at(x, row, 1);
            tests += capture.at(x, row, 2);
        }
    if (counts.rays == 0)
    {
        error = "the debug=traversal-counts capture has no mirror pixel";
        return false;
    }
    const double rays = double(counts.rays);
    counts.stepsPerRay = steps / rays;
    counts.nodeFetchesPerRay = fetches / rays;
    counts.triangleTestsPerRay = tests / rays;
    return true;
}

} // namespace osgrt::bench
