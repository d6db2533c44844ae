// The bundled scenes, each built in code so its content is reviewable and
// reproducible; osgrt-make-scenes writes them to scenes/*.osgt.
#pragma once

#include <osg/Node>

namespace osgrt::scenes
{

osg::ref_ptr<osg::Node> makeDefaultScene();
osg::ref_ptr<osg::Node> makeCornellBoxScene();
osg::ref_ptr<osg::Node> makeFacingMirrorsScene();
osg::ref_ptr<osg::Node> makeCurvedMirrorTexturesScene();
osg::ref_ptr<osg::Node> makeSixteenTexturesScene();
osg::ref_ptr<osg::Node> makeSeveralLightsScene();
osg::ref_ptr<osg::Node> makeAnimatedMirrorScene();
osg::ref_ptr<osg::Node> makeInstancedShapesScene();
osg::ref_ptr<osg::Node> makeAnimatedShapesScene();

} // namespace osgrt::scenes
