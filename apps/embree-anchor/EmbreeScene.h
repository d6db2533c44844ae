#ifndef OSGRT_ANCHOR_EMBREESCENE_H
#define OSGRT_ANCHOR_EMBREESCENE_H

#include "collect/CollectedScene.h"

#include <embree3/rtcore.h>

#include <osg/Vec3d>

#include <cstddef>
#include <string>

namespace osgrt::anchor
{

/// A CollectedScene's world triangles as one Embree 3 scene, the CPU anchor the plugin's
/// reflection tracing is measured against. Each collected drawable becomes one
/// RTC_GEOMETRY_TYPE_TRIANGLE with geometry ID = drawable index and primitive ID = triangle
/// index, so Embree's hits name triangles exactly as the collector, the reference tracer and the
/// plugin's debug output do.
///
/// Positions are stored in float relative to the centre of the box around all vertices, the
/// origin the plugin's packer rebases the GPU's positions on, so both trace the same float
/// triangles; rays are rebased the same way (EmbreeTracer).
class EmbreeScene
{
public:
    /// Builds and commits the scene (default build quality, as an application would) and times
    /// it. On failure valid() is false and error() says why.
    explicit EmbreeScene(const CollectedScene& scene);
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    bool valid() const { return _scene != nullptr && _error.empty(); }
    const std::string& error() const { return _error; }

    RTCScene handle() const { return _scene; }
    const osg::Vec3d& origin() const { return _origin; }
    std::size_t triangleCount() const { return _triangles; }
    /// Wall-clock seconds of geometry creation, upload and rtcCommitScene (the BVH build), not
    /// of the device's creation.
    double buildSeconds() const { return _buildSeconds; }
    /// Whether this Embree build traces rtcIntersect8 packets natively (8-wide SIMD, AVX), by
    /// RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED; if not, Embree splits them into single rays.
    bool nativeRay8() const { return _nativeRay8; }

private:
    static void reportError(void* self, RTCError code, const char* message);

    RTCDevice _device = nullptr;
    RTCScene _scene = nullptr;
    osg::Vec3d _origin;
    std::size_t _triangles = 0;
    double _buildSeconds = 0.0;
    bool _nativeRay8 = false;
    std::string _error;
};

} // namespace osgrt::anchor

#endif
