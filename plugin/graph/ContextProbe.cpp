#include "graph/ContextProbe.h"

#include "pack/MaxTextureBufferSizeQuery.h"

#include <OpenThreads/ScopedLock>
#include <osg/GraphicsContext>
#include <osg/Shader>

namespace osgrt
{
namespace
{

std::string firstLine(const std::string& text)
{
    const std::size_t start = text.find_first_not_of(" \t\r\n");
    if (start == std::string::npos) return "no log";
    const std::size_t end = text.find_first_of("\r\n", start);
    return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

std::string describeLinkFailure(osg::State& state, const osg::Program& program)
{
    for (unsigned int i = 0; i < program.getNumShaders(); ++i)
    {
        const osg::Shader* shader = program.getShader(i);
        osg::Shader::PerContextShader* compiled = shader ? shader->getPCS(state) : nullptr;
        if (!compiled || compiled->isCompiled()) continue;
        std::string log;
        compiled->getInfoLog(log);
        return shader->getName() + " does not compile: " + firstLine(log);
    }
    std::string log;
    osg::Program::PerContextProgram* linked = program.getPCP(state);
    if (linked) linked->getInfoLog(log);
    return "the program does not link: " + firstLine(log);
}

} // namespace

ContextFindings probeCurrentContext(osg::State& state, osg::Program& program)
{
    ContextFindings findings;
    findings.maxTextureBufferTexels = queryCurrentMaxTextureBufferSize();
    program.compileGLObjects(state);
    osg::Program::PerContextProgram* linked = program.getPCP(state);
    findings.programLinked = linked && linked->isLinked();
    if (!findings.programLinked) findings.programProblem = describeLinkFailure(state, program);
    return findings;
}

ContextProbeOperation::ContextProbeOperation(osg::Program* program)
    : osg::GraphicsOperation("osgRaytrace::ContextProbeOperation", false), _program(program)
{
}

void ContextProbeOperation::operator()(osg::GraphicsContext* context)
{
    if (!context || !context->getState()) return;
    const ContextFindings findings = probeCurrentContext(*context->getState(), *_program);
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    _findings = findings;
    _done = true;
}

bool ContextProbeOperation::done() const
{
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    return _done;
}

ContextFindings ContextProbeOperation::findings() const
{
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    return _findings;
}

} // namespace osgrt
