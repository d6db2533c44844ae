#ifndef OSGRT_FUZZ_FUZZEDSCENEGRAPH_H
#define OSGRT_FUZZ_FUZZEDSCENEGRAPH_H

#include "FuzzInput.h"

#include <collect/SceneCollector.h>

#include <osg/Node>
#include <osg/ref_ptr>

namespace osgrt_fuzz
{

/// A scene graph described by fuzzer bytes, made of what hostile or broken model files contain:
/// groups, switches, LODs, shared subgraphs, nested cameras, billboards; MatrixTransforms with
/// singular, mirroring, NaN or infinite matrices, PositionAttitudeTransforms with zero scale or
/// non-unit quaternions, ABSOLUTE_RF frames; geometries whose vertex, normal, colour and texcoord
/// arrays have unrelated sizes and types (also none, also empty), any binding, out-of-range
/// indices, DrawArrays/DrawArrayLengths counts far past the arrays, unsupported primitive
/// modes; state sets with materials, textures (odd formats and types, no image, empty images),
/// TexEnv/TexGen/LightModel and override/protected values; light sources with any parameters;
/// ReflectionCoefficient user values of every type and value.
///
/// What the harness allocates is bounded (a few dozen nodes, arrays of at most 48 elements,
/// images of at most 8x8), so any large allocation seen in a run is the code under test's.
osg::ref_ptr<osg::Node> buildFuzzedSceneGraph(FuzzInput& in);

/// Collect options from the same bytes: reflect= rules, headlight, traversal mode.
osgrt::CollectOptions fuzzedCollectOptions(FuzzInput& in);

} // namespace osgrt_fuzz

#endif
