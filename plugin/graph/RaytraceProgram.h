#ifndef OSGRT_GRAPH_RAYTRACEPROGRAM_H
#define OSGRT_GRAPH_RAYTRACEPROGRAM_H

#include <osg/Program>
#include <osg/ref_ptr>

#include <string>

namespace osgrt
{

/// Pass 2's program from shaders/raytrace.vert.glsl and raytrace.frag.glsl, includes expanded
/// (embedded copies, or $OSGRT_SHADER_DIR). Null with `error` set when a source cannot be
/// loaded; compile errors show at draw time through OSG's own shader log.
osg::ref_ptr<osg::Program> createRaytraceProgram(std::string& error);

} // namespace osgrt

#endif
