#ifndef OSGRT_CLI_TOOLVERSION_H
#define OSGRT_CLI_TOOLVERSION_H

#include <string>

namespace osgrt::cli
{

/// The project's version (CMake's PROJECT_VERSION), e.g. "0.1.0".
const char* projectVersion();

/** A tool's --version text, "PROGRAM (osgRaytrace) VERSION" and a newline: the GNU form, which
 * help2man reads when the packages generate the manual pages.*/
std::string versionText(const char* program);

} // namespace osgrt::cli

#endif
