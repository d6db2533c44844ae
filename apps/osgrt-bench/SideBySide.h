#ifndef OSGRT_BENCH_SIDEBYSIDE_H
#define OSGRT_BENCH_SIDEBYSIDE_H

#include "Spread.h"
#include "TimedRender.h"

#include <string>

namespace osgrt::bench
{

/// One scene's reflection pass with two option strings, taking turns frame by frame in one
/// viewer (renderAlternating), so that the ratio holds on a machine whose load changes.
struct SideBySide
{
    Spread passMs;      ///< with the first options
    Spread otherPassMs; ///< with the first options followed by the other
    /// Per round, the other's pass time over the first's.
    Spread ratio;
};

/// Renders request.sceneFile with `options` and with `options` + " " + `other` in turns,
/// request.frames rounds after an untimed one. False (error set) when a render fails.
bool measureSideBySide(const RenderRequest& request, const std::string& options,
                       const std::string& other, SideBySide& result, std::string& error);

} // namespace osgrt::bench

#endif
