#include "GpuReflectionRays.h"

#include <cmath>

namespace osgrt::bench
{

bool readGpuReflectionRays(const reference::FloatImage& origin,
                           const reference::FloatImage& direction,
                           const reference::FloatImage& firstHit, GpuReflectionRays& rays,
                           std::string& error)
{
    const int width = origin.width(), height = origin.height();
    if (direction.width() != width || direction.height() != height || firstHit.width() != width ||
        firstHit.height() != height)
    {
        error = "the debug captures differ in size";
        return false;
    }
    rays = GpuReflectionRays();
    for (int row = 0; row < height; ++row)
        for (int x = 0; x < width; ++x)
        {
            const float alpha = firstHit.at(x, row, 3);
            const bool written = alpha < 0.0f;
            if (written != (origin.at(x, row, 3) < 0.0f) ||
                written != (direction.at(x, row, 3) < 0.0f))
            {
                error = "pixel (" + std::to_string(x) + ", " + std::to_string(row) +
                        ") is a mirror pixel in some debug captures only";
                return false;
            }
            if (!written) continue;
            anchor::AnchorRay ray;
            ray.origin.set(origin.at(x, row, 0), origin.at(x, row, 1), origin.at(x, row, 2));
            ray.direction.set(direction.at(x, row, 0), direction.at(x, row, 1),
                              direction.at(x, row, 2));
            rays.rays.push_back(ray);
            rays.pixels.push_back({x, row});
            anchor::AnchorHit hit;
            if (firstHit.at(x, row, 0) >= 0.0f)
            {
                hit.drawable = std::int32_t(std::lround(firstHit.at(x, row, 0)));
                hit.triangle = std::int32_t(std::lround(firstHit.at(x, row, 1)));
                hit.t = firstHit.at(x, row, 2);
            }
            rays.hits.push_back(hit);
            rays.tracedRays += std::uint64_t(std::lround(-alpha));
        }
    return true;
}

double firstHitAgreement(const std::vector<anchor::AnchorHit>& a,
                         const std::vector<anchor::AnchorHit>& b, double tieDistance)
{
    if (a.empty() || a.size() != b.size()) return a.size() == b.size() ? 1.0 : 0.0;
    std::size_t same = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (anchor::sameFirstHit(a[i], b[i], tieDistance)) ++same;
    return double(same) / double(a.size());
}

} // namespace osgrt::bench
