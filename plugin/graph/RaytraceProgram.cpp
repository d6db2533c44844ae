#include "graph/RaytraceProgram.h"

#include "shadersource/ShaderSource.h"

#include <osg/Shader>

namespace osgrt
{

osg::ref_ptr<osg::Program> createRaytraceProgram(std::string& error)
{
    const struct
    {
        osg::Shader::Type type;
        const char* file;
    } stages[] = {{osg::Shader::VERTEX, "raytrace.vert.glsl"},
                  {osg::Shader::FRAGMENT, "raytrace.frag.glsl"}};

    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->setName("osgRaytrace reflection pass");
    for (const auto& stage : stages)
    {
        std::string problem;
        const std::string source = loadShaderWithIncludes(stage.file, problem);
        if (source.empty())
        {
            error = std::string("cannot load shader ") + stage.file + ": " + problem;
            return nullptr;
        }
        osg::ref_ptr<osg::Shader> shader = new osg::Shader(stage.type, source);
        shader->setName(stage.file);
        program->addShader(shader.get());
    }
    return program;
}

} // namespace osgrt
