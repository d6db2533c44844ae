#ifndef OSGRT_COLLECT_NAMEGLOB_H
#define OSGRT_COLLECT_NAMEGLOB_H

#include <string>

namespace osgrt
{

/// Whole-string glob match: '*' matches any run of characters (also none), '?' exactly one;
/// every other character matches itself, case-sensitively (OSG names are case-sensitive).
/// There are no brackets or escapes, so a name containing '*' or '?' is matched by those
/// characters acting as wildcards.
bool matchesGlob(const std::string& glob, const std::string& name);

} // namespace osgrt

#endif
