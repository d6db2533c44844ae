#ifndef OSGRT_VIEW_FULLSCREENKEYHANDLER_H
#define OSGRT_VIEW_FULLSCREENKEYHANDLER_H

#include <osgGA/GUIEventHandler>

#include <functional>

namespace osgrt
{

/** 'f' toggles full screen, as osgViewer's WindowSizeHandler does for windows OSG owns; that
 * handler does nothing on an embedded window, so the toggle is the application's callback.*/
class FullscreenKeyHandler : public osgGA::GUIEventHandler
{
public:
    explicit FullscreenKeyHandler(std::function<void()> toggle) : _toggle(std::move(toggle)) {}

    bool handle(const osgGA::GUIEventAdapter& event, osgGA::GUIActionAdapter&) override;
    void getUsage(osg::ApplicationUsage& usage) const override;

private:
    std::function<void()> _toggle;
};

} // namespace osgrt

#endif
