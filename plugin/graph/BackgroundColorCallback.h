#ifndef OSGRT_GRAPH_BACKGROUNDCOLORCALLBACK_H
#define OSGRT_GRAPH_BACKGROUNDCOLORCALLBACK_H

#include <osg/NodeCallback>
#include <osg/Uniform>
#include <osg/ref_ptr>

namespace osgrt
{

/// A cull callback that copies the clear colour of the camera being culled into the
/// osgrt_backgroundColor uniform: a reflection ray that hits nothing shows what the rasterizer
/// shows where there is no geometry (docs/shading-model.md §5), whatever the application set.
class BackgroundColorCallback : public osg::NodeCallback
{
public:
    explicit BackgroundColorCallback(osg::Uniform* background) : _background(background) {}

    void operator()(osg::Node* node, osg::NodeVisitor* visitor) override;

private:
    osg::ref_ptr<osg::Uniform> _background;
};

} // namespace osgrt

#endif
