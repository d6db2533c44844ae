// The bundled scenes, each built in code so its content is reviewable and
// reproducible; osgrt-make-scenes writes them to scenes/*.osgt.
#pragma once

#include <osg/Node>

namespace osgrt::scenes
{

osg::ref_ptr<osg::Node> makeDefaultScene();

} // namespace osgrt::scenes
