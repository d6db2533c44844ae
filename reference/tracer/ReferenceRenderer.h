#ifndef OSGRT_REFERENCE_REFERENCERENDERER_H
#define OSGRT_REFERENCE_REFERENCERENDERER_H

#include "ViewerCamera.h"

#include "../image/FloatImage.h"
#include "collect/CollectedScene.h"

#include <string>
#include <vector>

namespace osgrt::reference
{

/// Everything one reference render produces; every image is width x height, row 0 on top.
struct ReferenceImages
{
    /// R, G, B, A: the final pixel (the mean of its sub-samples when supersampled). Per sample,
    /// with the primary ray's hit at depth 0:
    ///   no hit:       the clear colour (alpha 1 too)
    ///   k0 > 0 and maxDepth >= 1:
    ///                 RGB = (1 - k0) local0 + k0 trace(reflected, 1)
    ///                 A   = k0 k0 + (1 - k0) a0 (pass 2's BlendFunc(SRC_ALPHA,
    ///                       ONE_MINUS_SRC_ALPHA) applied to alpha as well)
    ///   otherwise:    local0 (its alpha: d_cm's, or the unlit colour's, through the TexEnv)
    FloatImage colour;
    /// R, G, B = 1 where the primary hit's drawable is reflective (k > 0), else 0; A = 1.
    FloatImage reflectiveMask;
    /// R, G, B = 1 where the pixel is mirror interior, else 0; A = 1. Interior: every
    /// sub-sample (the centre alone without supersampling) follows the same path of drawables
    /// (pathDrawables: the same mirror hit first, the same drawable hit by its reflection ray,
    /// and so on down to the depth limit), whose first drawable reflects and whose first
    /// reflection ray hits a drawable. What differs across such a pixel is shading (texture
    /// filtering), not a geometric edge, which one sample per pixel cannot resolve anyway.
    FloatImage interiorMask;
    /// "drawable", "triangle", "t": the primary hit (CollectedScene drawable index, triangle
    /// within it, distance from the eye along the unit ray); -1 in all three where nothing is hit.
    FloatImage firstHit;
    /// R, G, B = trace(reflected, 1) and A = k0 where the primary hit reflects, 0 elsewhere: what
    /// pass 2 writes (and blends with alpha A), so that expected = (1 - A) pass1 + A RGB can be
    /// formed over any pass-1 image, e.g. fixed-function osgrt-render output.
    FloatImage reflection;
    /// "drawable", "triangle", "t" as in firstHit, for the first reflection ray of a pixel whose
    /// primary hit reflects (the ray pass 2 traces first); -1 in all three where that ray hits
    /// nothing, and where there is no reflection ray.
    FloatImage reflectionFirstHit;
    /// "ox", "oy", "oz", "dx", "dy", "dz": that reflection ray, origin in world coordinates and
    /// unit direction; 0 where there is none.
    FloatImage reflectionRay;

    /// Problems that make the image deviate from what GL would draw (SurfaceShader::warnings).
    std::vector<std::string> warnings;
};

/// Ray traces `scene` as seen by `camera` with at most `maxDepth` reflection bounces
/// (docs/shading-model.md). `samplesPerPixel` (SubPixelPattern::isValidCount) = 1: one primary
/// ray through each pixel centre; N > 1: `colour` is the mean of N stratified, jittered
/// sub-samples (a box filter over the pixel square), each traced as the one sample is, while the
/// other images still describe the pixel-centre ray. `rayCones`: lod=cones, the centre ray's
/// reflection carries the mirror pixel's ray cone and samples textures at its level of detail
/// (RayCones.h); sub-samples (N > 1) point-sample, so the supersampled ground truth stays
/// unfiltered.
ReferenceImages renderReference(const CollectedScene& scene, const ViewerCamera& camera,
                                int maxDepth, int samplesPerPixel = 1, bool rayCones = false);

} // namespace osgrt::reference

#endif
