#ifndef OSGRT_COLLECT_VIEWERDEFAULTS_H
#define OSGRT_COLLECT_VIEWERDEFAULTS_H

#include <osg/Light>
#include <osg/StateSet>
#include <osg/ref_ptr>

namespace osgrt
{

/// The part of osgviewer's master-camera StateSet that decides how a drawable is lit, which the
/// scene inherits as if it were the root's parent (SceneView::cull pushes it first):
/// - osg::View's constructor calls StateSet::setGlobalDefaults(): a Material with ColorMode
///   AMBIENT_AND_DIFFUSE (other values osg::Material's defaults), ON;
/// - SceneView::setDefaults(HEADLIGHT), which osgViewer::Renderer calls for the default
///   View::HEADLIGHT lighting mode: GL_LIGHTING ON, GL_LIGHT0 ON, and a LightModel with ambient
///   intensity (0.1, 0.1, 0.1, 1), ON.
/// Depth test and blending, also set there, do not affect what the collector records.
osg::ref_ptr<osg::StateSet> createViewerGlobalStateSet();

/// The light osg::View::setLightingMode(HEADLIGHT) creates: light 0, ambient (0,0,0,1), diffuse
/// (0.8,0.8,0.8,1), specular (1,1,1,1), everything else osg::Light's defaults, i.e. position
/// (0,0,1,0) and spot direction (0,0,-1) in eye space. SceneView applies it with an identity
/// modelview (RenderStage::addPositionedAttribute(NULL, light)), so it is a directional light
/// shining from the camera along the view direction.
osg::ref_ptr<osg::Light> createViewerHeadlight();

} // namespace osgrt

#endif
