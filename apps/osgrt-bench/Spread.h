#ifndef OSGRT_BENCH_SPREAD_H
#define OSGRT_BENCH_SPREAD_H

#include <vector>

namespace osgrt::bench
{

/// Median and range of a few timings: with N = 5 frames quartiles say no more than min and max.
struct Spread
{
    double median = 0.0;
    double min = 0.0;
    double max = 0.0;
};

/// The median of an even count is the mean of the middle two. All zero for no values.
Spread spreadOf(std::vector<double> values);

} // namespace osgrt::bench

#endif
