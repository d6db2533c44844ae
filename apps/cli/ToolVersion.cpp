#include "ToolVersion.h"

namespace osgrt::cli
{

const char* projectVersion()
{
    return OSGRT_PROJECT_VERSION;
}

std::string versionText(const char* program)
{
    return std::string(program) + " (osgRaytrace) " + projectVersion() + "\n";
}

} // namespace osgrt::cli
