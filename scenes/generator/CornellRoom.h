// The open Cornell-style room several bundled scenes stand in, built once so the
// scenes that share it cannot drift apart.
#pragma once

#include <osg/Group>

namespace osgrt::scenes
{

// Adds the floor, ceiling, white back wall, red left and green right wall of a box
// spanning x,y in [-1,1] and z in [0,2], open towards -y (osgviewer's home camera),
// every wall facing inwards. With `checkeredFloor` the floor carries an 8x8 checker.
void addCornellRoom(osg::Group& root, bool checkeredFloor);

} // namespace osgrt::scenes
