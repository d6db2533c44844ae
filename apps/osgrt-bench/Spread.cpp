#include "Spread.h"

#include <algorithm>

namespace osgrt::bench
{

Spread spreadOf(std::vector<double> values)
{
    Spread spread;
    if (values.empty()) return spread;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    spread.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
    spread.min = values.front();
    spread.max = values.back();
    return spread;
}

} // namespace osgrt::bench
