#include "headless/HeadlessGraphicsContext.h"

#include <osg/State>

#include <cstdio>
#include <cstdlib>
#include <ostream>

namespace osgrt
{

void HeadlessGraphicsContext::attachNewState()
{
    setState(new osg::State);
    getState()->setGraphicsContext(this);
    if (_traits->sharedContext.valid())
    {
        getState()->setContextID(_traits->sharedContext->getState()->getContextID());
        incrementContextIDUsageCount(getState()->getContextID());
    }
    else
    {
        getState()->setContextID(osg::GraphicsContext::createNewContextID());
    }
}

bool HeadlessGraphicsContext::parseGLVersion(const std::string& text, int& major, int& minor)
{
    char trailing = 0;
    return std::sscanf(text.c_str(), "%d.%d%c", &major, &minor, &trailing) == 2 && major >= 1 &&
           minor >= 0;
}

void printBackend(std::ostream& out, const std::string& prefix,
                  const HeadlessGraphicsContext& context)
{
    const char* chosenBy = std::getenv("OSGRT_BACKEND_CHOSEN_BY");
    out << prefix << ": backend: " << context.getBackendName() << " ("
        << (chosenBy && *chosenBy ? chosenBy : "direct") << "): " << context.describeBackend()
        << std::endl;
}

} // namespace osgrt
