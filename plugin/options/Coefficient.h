#ifndef OSGRT_OPTIONS_COEFFICIENT_H
#define OSGRT_OPTIONS_COEFFICIENT_H

#include <string>

namespace osgrt
{

/// Reads a reflection coefficient as reflect=NAME_GLOB:COEF and floor=COEF write it: a plain
/// decimal number (no trailing characters, no nan/inf) in [0,1]. On failure returns false and
/// sets `reason` to "COEF 'abc' is not a number" or "COEF 1.5 is outside [0,1]".
bool parseCoefficient(const std::string& number, float& value, std::string& reason);

/// The shortest decimal that parseCoefficient (double, then float) reads back to `value`:
/// describeRaytraceOptions spells coefficients with it so that its text round-trips.
std::string coefficientText(float value);

} // namespace osgrt

#endif
