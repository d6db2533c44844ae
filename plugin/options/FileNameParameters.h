#ifndef OSGRT_OPTIONS_FILENAMEPARAMETERS_H
#define OSGRT_OPTIONS_FILENAMEPARAMETERS_H

#include <string>

namespace osgrt
{

/// Splits a file name whose `.raytrace` is already stripped into the model's file name and the
/// parameters written into it: `dir/model.osgt.depth=2,reflect=*.glass:0.5` gives
/// `dir/model.osgt` and `depth=2,reflect=*.glass:0.5`; `dir/model.osgt` has no parameters.
///
/// The parameters start after the leftmost '.' of the base name whose remainder
/// looksLikeParameters(): not simply the last '.', because coefficients and globs contain dots
/// (`reflect=Mirror:0.9`), and not a '.' in the directory part. Returns true when parameters
/// were found.
bool splitFileNameParameters(const std::string& name, std::string& modelFile,
                             std::string& parameters);

} // namespace osgrt

#endif
