#include "ScalingBench.h"

#include "ReportFormat.h"

#include <cmath>
#include <functional>
#include <sstream>

namespace osgrt::bench
{
namespace
{

using ScalingColumn = ReportColumn<ScalingRow>;

/// The one list of columns, in CSV order; JSON uses the same names.
const std::vector<ScalingColumn>& scalingColumns()
{
    using R = const ScalingRow&;
    static const std::vector<ScalingColumn> columns = {
        {"requested_triangles", [](R r) { return number(double(r.requestedTriangles)); }},
        {"triangles", [](R r) { return number(double(r.triangles)); }},
        {"accel", [](R r) { return text(r.accel); }},
        {"options", [](R r) { return text(r.options); }},
        {"width", [](R r) { return number(r.width); }},
        {"height", [](R r) { return number(r.height); }},
        {"reduced_size", [](R r) { return number(r.reducedSize ? 1 : 0); }},
        {"frames", [](R r) { return number(r.frames); }},
        {"frame_ms_median", [](R r) { return number(r.frameMs.median); }},
        {"frame_ms_min", [](R r) { return number(r.frameMs.min); }},
        {"frame_ms_max", [](R r) { return number(r.frameMs.max); }},
        {"reflection_pass_ms", [](R r) { return number(r.passMs.median); }},
        {"reflection_pass_ms_min", [](R r) { return number(r.passMs.min); }},
        {"reflection_pass_ms_max", [](R r) { return number(r.passMs.max); }},
        {"reflection_rays", [](R r) { return number(double(r.reflectionRays)); }},
        {"gpu_rays_per_s", [](R r) { return number(r.gpuRaysPerSecond.median); }},
        {"embree_rays", [](R r) { return number(double(r.embreeRays)); }},
        {"embree_threads", [](R r) { return number(r.embreeThreads); }},
        {"embree_rays_per_s", [](R r) { return number(r.embreeRaysPerSecond.median); }},
        {"gpu_over_embree", [](R r) { return number(r.gpuOverEmbree.median); }},
        {"packed_bytes_per_triangle", [](R r) { return number(r.packedBytesPerTriangle); }},
        {"bvh_build_ms", [](R r) { return number(r.bvhBuildMs); }},
        {"embree_build_ms", [](R r) { return number(r.embreeBuildMs); }},
        {"first_hit_agreement", [](R r) { return number(r.firstHitAgreement); }},
        {"gl_errors", [](R r) { return number(r.glErrors); }},
        // Appended with --repeat: the columns above that are rates or times hold the median
        // over the repetitions, these their spread, then the packet anchor.
        {"repeats", [](R r) { return number(r.repeats); }},
        {"gpu_rays_per_s_min", [](R r) { return number(r.gpuRaysPerSecond.min); }},
        {"gpu_rays_per_s_max", [](R r) { return number(r.gpuRaysPerSecond.max); }},
        {"embree_rays_per_s_min", [](R r) { return number(r.embreeRaysPerSecond.min); }},
        {"embree_rays_per_s_max", [](R r) { return number(r.embreeRaysPerSecond.max); }},
        {"gpu_over_embree_min", [](R r) { return number(r.gpuOverEmbree.min); }},
        {"gpu_over_embree_max", [](R r) { return number(r.gpuOverEmbree.max); }},
        {"embree8_rays_per_s", [](R r) { return number(r.embree8RaysPerSecond.median); }},
        {"embree8_rays_per_s_min", [](R r) { return number(r.embree8RaysPerSecond.min); }},
        {"embree8_rays_per_s_max", [](R r) { return number(r.embree8RaysPerSecond.max); }},
        {"gpu_over_embree8", [](R r) { return number(r.gpuOverEmbree8.median); }},
        {"gpu_over_embree8_min", [](R r) { return number(r.gpuOverEmbree8.min); }},
        {"gpu_over_embree8_max", [](R r) { return number(r.gpuOverEmbree8.max); }},
        {"embree8_native", [](R r) { return number(r.embree8Native ? 1 : 0); }},
        {"embree8_first_hit_agreement", [](R r) { return number(r.embree8FirstHitAgreement); }},
        {"steps_per_ray", [](R r) { return number(r.work.stepsPerRay); }},
        {"node_fetches_per_ray", [](R r) { return number(r.work.nodeFetchesPerRay); }},
        {"triangle_tests_per_ray", [](R r) { return number(r.work.triangleTestsPerRay); }},
        {"pass_over_bvh", [](R r) { return number(r.passOverBvh.median); }},
        {"pass_over_bvh_min", [](R r) { return number(r.passOverBvh.min); }},
        {"pass_over_bvh_max", [](R r) { return number(r.passOverBvh.max); }},
    };
    return columns;
}

const ScalingRow* findRow(const std::vector<ScalingRow>& rows, std::size_t triangles,
                          const std::string& accel)
{
    for (const ScalingRow& row : rows)
        if (row.triangles == triangles && row.accel == accel) return &row;
    return nullptr;
}

std::string format(double value)
{
    std::ostringstream out;
    out.precision(4);
    out << value;
    return out.str();
}

} // namespace

ScalingRatios computeScalingRatios(const std::vector<ScalingRow>& rows)
{
    ScalingRatios ratios;
    if (rows.empty()) return ratios;
    std::size_t smallestGap = 0;
    for (const ScalingRow& row : rows)
    {
        ratios.largestTriangles = std::max(ratios.largestTriangles, row.triangles);
        const std::size_t gap =
            row.triangles > 10000 ? row.triangles - 10000 : 10000 - row.triangles;
        if (ratios.tenThousandTriangles == 0 || gap < smallestGap)
        {
            ratios.tenThousandTriangles = row.triangles;
            smallestGap = gap;
        }
    }
    const std::size_t largest = ratios.largestTriangles;
    const ScalingRow* bvh = findRow(rows, largest, "bvh");
    const ScalingRow* spheres = findRow(rows, largest, "spheres");
    if (bvh && spheres && bvh->passMs.median > 0.0 && spheres->gpuRaysPerSecond.median > 0.0)
    {
        if (bvh->width == spheres->width && bvh->height == spheres->height)
        {
            ratios.bvhSpeedUpOverSpheres = spheres->passMs.median / bvh->passMs.median;
            ratios.notes.push_back("bvh over spheres at " + std::to_string(largest) +
                                   " triangles: reflection-pass time, same image size");
        }
        else
        {
            ratios.bvhSpeedUpOverSpheres =
                bvh->gpuRaysPerSecond.median / spheres->gpuRaysPerSecond.median;
            ratios.notes.push_back("bvh over spheres at " + std::to_string(largest) +
                                   " triangles: reflection rays per second, spheres measured at " +
                                   std::to_string(spheres->width) + "x" +
                                   std::to_string(spheres->height) + " and bvh at " +
                                   std::to_string(bvh->width) + "x" + std::to_string(bvh->height));
        }
    }
    const ScalingRow* bvhTenK = findRow(rows, ratios.tenThousandTriangles, "bvh");
    if (bvh && bvhTenK && bvhTenK->passMs.median > 0.0 && bvh->width == bvhTenK->width &&
        bvh->height == bvhTenK->height)
    {
        ratios.bvhLargestOverTenThousand = bvh->passMs.median / bvhTenK->passMs.median;
        ratios.notes.push_back("bvh reflection-pass time at " + std::to_string(largest) + " over " +
                               std::to_string(ratios.tenThousandTriangles) + " triangles");
    }
    // The GPU path's structure: bvh, else the first one measured.
    const std::string gpuAccel = bvh ? std::string("bvh") : rows.front().accel;
    const ScalingRow* gpu = findRow(rows, largest, gpuAccel);
    if (gpu)
    {
        ratios.gpuOverEmbree = gpu->gpuOverEmbree.median;
        ratios.gpuOverEmbree8 = gpu->gpuOverEmbree8.median;
    }
    // Both ratios at every size, with their spread over the repetitions.
    for (const ScalingRow& row : rows)
    {
        if (row.accel != gpuAccel || !(row.embreeRaysPerSecond.median > 0.0)) continue;
        ratios.notes.push_back(
            "GPU path (" + row.accel + ") over Embree on " + std::to_string(row.embreeThreads) +
            " threads, " + std::to_string(row.triangles) + " triangles, median (min-max) of " +
            std::to_string(row.repeats) + " repetitions: rtcIntersect1 " +
            format(row.gpuOverEmbree.median) + " (" + format(row.gpuOverEmbree.min) + "-" +
            format(row.gpuOverEmbree.max) + "), rtcIntersect8 " +
            (row.embree8Native ? "native " : "emulated ") + format(row.gpuOverEmbree8.median) +
            " (" + format(row.gpuOverEmbree8.min) + "-" + format(row.gpuOverEmbree8.max) + "); " +
            format(row.gpuRaysPerSecond.median / 1e6) + " M / " +
            format(row.embreeRaysPerSecond.median / 1e6) + " M / " +
            format(row.embree8RaysPerSecond.median / 1e6) + " M rays/s");
    }
    return ratios;
}

void writeScalingCsv(std::ostream& out, const BenchEnvironment& environment,
                     const std::vector<ScalingRow>& rows)
{
    writeCsvTable(out, scalingColumns(), rows, environmentFields(environment));
}

void writeScalingJson(std::ostream& out, const BenchEnvironment& environment,
                      const BenchOptions& options, const std::vector<ScalingRow>& rows,
                      const ScalingRatios& ratios)
{
    writeJsonEnvironment(out, environmentFields(environment));
    out << ",\n  \"width\": " << options.width << ",\n  \"height\": " << options.height
        << ",\n  \"rows\": ";
    writeJsonRows(out, scalingColumns(), rows);
    auto ratio = [](double value) { return jsonValue(value > 0.0 ? number(value) : number(NAN)); };
    out << ",\n  \"ratios\": {\n    \"largest_triangles\": " << ratios.largestTriangles
        << ",\n    \"ten_thousand_triangles\": " << ratios.tenThousandTriangles
        << ",\n    \"bvh_speed_up_over_spheres\": " << ratio(ratios.bvhSpeedUpOverSpheres)
        << ",\n    \"bvh_largest_over_ten_thousand\": " << ratio(ratios.bvhLargestOverTenThousand)
        << ",\n    \"gpu_over_embree\": " << ratio(ratios.gpuOverEmbree)
        << ",\n    \"gpu_over_embree8\": " << ratio(ratios.gpuOverEmbree8) << ",\n    \"notes\": [";
    for (std::size_t i = 0; i < ratios.notes.size(); ++i)
        out << (i ? ", " : "") << jsonString(ratios.notes[i]);
    out << "]\n  }\n}\n";
}

} // namespace osgrt::bench
