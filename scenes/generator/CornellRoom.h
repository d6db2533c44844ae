// The open Cornell-style room several bundled scenes stand in, built once so the
// scenes that share it cannot drift apart.
#pragma once

#include <osg/Geode>
#include <osg/Group>
#include <osg/LightSource>

namespace osgrt::scenes
{

// Adds the floor, ceiling, white back wall, red left and green right wall of a box
// spanning x,y in [-1,1] and z in [0,2], open towards -y (osgviewer's home camera),
// every wall facing inwards. With `checkeredFloor` the floor carries an 8x8 checker.
void addCornellRoom(osg::Group& root, bool checkeredFloor);

// The room's white point light just under the ceiling, attenuated, enabled on stateRoot.
osg::ref_ptr<osg::LightSource> makeCeilingLight(osg::StateSet& stateRoot);

// The flat mirror on the back wall (ReflectionCoefficient 0.85).
osg::ref_ptr<osg::Geode> makeBackWallMirror();

// A chrome sphere (ReflectionCoefficient 0.7).
osg::ref_ptr<osg::Geode> makeChromeSphere(const osg::Vec3& centre, float radius);

} // namespace osgrt::scenes
