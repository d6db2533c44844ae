#include "FullscreenKeyHandler.h"

#include <osg/ApplicationUsage>

namespace osgrt
{

bool FullscreenKeyHandler::handle(const osgGA::GUIEventAdapter& event, osgGA::GUIActionAdapter&)
{
    if (event.getHandled() || event.getEventType() != osgGA::GUIEventAdapter::KEYDOWN ||
        event.getKey() != 'f')
        return false;
    _toggle();
    return true;
}

void FullscreenKeyHandler::getUsage(osg::ApplicationUsage& usage) const
{
    usage.addKeyboardMouseBinding("f", "Toggle full screen");
}

} // namespace osgrt
