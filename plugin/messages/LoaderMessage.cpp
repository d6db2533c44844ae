#include "messages/LoaderMessage.h"

namespace osgrt
{

const char* stageName(LoaderStage stage)
{
    switch (stage)
    {
    case LoaderStage::Options:
        return "options";
    case LoaderStage::Load:
        return "load";
    case LoaderStage::Collect:
        return "collect";
    case LoaderStage::Pack:
        return "pack";
    case LoaderStage::Graph:
        return "graph";
    case LoaderStage::Context:
        return "context";
    }
    return "unknown";
}

std::string loaderMessage(const std::string& file, LoaderStage stage, const std::string& cause)
{
    return "osgdb_raytrace: " + file + ": " + stageName(stage) + ": " + cause;
}

} // namespace osgrt
