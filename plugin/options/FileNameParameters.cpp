#include "options/FileNameParameters.h"

#include "options/RaytraceOptions.h"

namespace osgrt
{

bool splitFileNameParameters(const std::string& name, std::string& modelFile,
                             std::string& parameters)
{
    const std::string::size_type slash = name.find_last_of("/\\");
    const std::string::size_type baseStart = slash == std::string::npos ? 0 : slash + 1;
    for (std::string::size_type dot = name.find('.', baseStart); dot != std::string::npos;
         dot = name.find('.', dot + 1))
    {
        const std::string rest = name.substr(dot + 1);
        if (dot > baseStart && looksLikeParameters(rest))
        {
            modelFile = name.substr(0, dot);
            parameters = rest;
            return true;
        }
    }
    modelFile = name;
    parameters.clear();
    return false;
}

} // namespace osgrt
