#include "EmbreeScene.h"

#include <osg/BoundingBox>

#include <chrono>
#include <cstdint>

namespace osgrt::anchor
{

void EmbreeScene::reportError(void* self, RTCError code, const char* message)
{
    EmbreeScene& scene = *static_cast<EmbreeScene*>(self);
    if (scene._error.empty())
        scene._error = "Embree error " + std::to_string(int(code)) + ": " +
                       (message ? message : "(no message)");
}

EmbreeScene::EmbreeScene(const CollectedScene& scene)
{
    _device = rtcNewDevice(nullptr);
    if (!_device)
    {
        _error =
            "rtcNewDevice failed (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")";
        return;
    }
    rtcSetDeviceErrorFunction(_device, &EmbreeScene::reportError, this);
    _nativeRay8 = rtcGetDeviceProperty(_device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) != 0;
    // The device (and its thread pool) is made once per application; the clock times what
    // every scene costs: conversion, upload and the build.
    const auto start = std::chrono::steady_clock::now();

    osg::BoundingBoxd box;
    for (const CollectedDrawable& drawable : scene.drawables)
        for (const osg::Vec3d& position : drawable.positions)
            box.expandBy(position);
    _origin = box.valid() ? box.center() : osg::Vec3d();

    _scene = rtcNewScene(_device);
    for (std::size_t d = 0; d < scene.drawables.size() && _error.empty(); ++d)
    {
        const std::vector<osg::Vec3d>& positions = scene.drawables[d].positions;
        const std::size_t triangles = positions.size() / 3;
        if (triangles == 0) continue;
        RTCGeometry geometry = rtcNewGeometry(_device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vertices = static_cast<float*>(
            rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                    3 * sizeof(float), 3 * triangles));
        auto* indices = static_cast<std::uint32_t*>(
            rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(std::uint32_t), triangles));
        if (vertices && indices)
        {
            for (std::size_t i = 0; i < 3 * triangles; ++i)
            {
                const osg::Vec3d p = positions[i] - _origin;
                vertices[3 * i + 0] = float(p.x());
                vertices[3 * i + 1] = float(p.y());
                vertices[3 * i + 2] = float(p.z());
                indices[i] = std::uint32_t(i);
            }
            rtcCommitGeometry(geometry);
            rtcAttachGeometryByID(_scene, geometry, unsigned(d));
        }
        rtcReleaseGeometry(geometry);
        _triangles += triangles;
    }
    if (_error.empty()) rtcCommitScene(_scene);
    _buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

EmbreeScene::~EmbreeScene()
{
    if (_scene) rtcReleaseScene(_scene);
    if (_device) rtcReleaseDevice(_device);
}

} // namespace osgrt::anchor
