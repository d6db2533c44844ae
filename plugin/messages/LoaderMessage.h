#ifndef OSGRT_MESSAGES_LOADERMESSAGE_H
#define OSGRT_MESSAGES_LOADERMESSAGE_H

#include <string>

namespace osgrt
{

/// The pipeline stage a message of the pseudo-loader comes from: reading the option string,
/// loading the model, collect (stage 1), pack (stage 2), graph (stage 3), and the rendering
/// context, which pass 2 first meets at its first cull.
enum class LoaderStage
{
    Options,
    Load,
    Collect,
    Pack,
    Graph,
    Context
};

const char* stageName(LoaderStage stage);

/// "osgdb_raytrace: <file>: <stage>: <cause>", the one line every warning and notice of the
/// pseudo-loader prints, so that a user of any viewer can tell which file and which stage a
/// message is about, and tests can match each failure by stage and cause.
std::string loaderMessage(const std::string& file, LoaderStage stage, const std::string& cause);

} // namespace osgrt

#endif
