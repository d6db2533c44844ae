#include "GpuPassTimer.h"

#include <osg/GL>
#include <osg/RenderInfo>
#include <osgUtil/CullVisitor>
#include <osgUtil/RenderBin>
#include <osgUtil/RenderStage>

namespace osgrt::bench
{

double GpuPassTimer::finishAndRead()
{
    glFinish();
    const std::chrono::duration<double, std::milli> since =
        std::chrono::steady_clock::now() - _epoch;
    return since.count();
}

struct FrameStartCallback : public osg::Camera::DrawCallback
{
    explicit FrameStartCallback(GpuPassTimer* timer) : timer(timer) {}
    void operator()(osg::RenderInfo&) const override
    {
        timer->_passDrawn = false;
        timer->_frameStart = timer->finishAndRead();
    }
    GpuPassTimer* timer;
};

struct FrameEndCallback : public osg::Camera::DrawCallback
{
    explicit FrameEndCallback(GpuPassTimer* timer) : timer(timer) {}
    void operator()(osg::RenderInfo&) const override
    {
        GpuFrameTime time;
        time.frameMs = timer->finishAndRead() - timer->_frameStart;
        if (timer->_passDrawn) time.reflectionPassMs = timer->_passEnd - timer->_passStart;
        timer->_frames.push_back(time);
    }
    GpuPassTimer* timer;
};

struct BinDrawCallback : public osgUtil::RenderBin::DrawCallback
{
    explicit BinDrawCallback(GpuPassTimer* timer) : timer(timer) {}
    void drawImplementation(osgUtil::RenderBin* bin, osg::RenderInfo& renderInfo,
                            osgUtil::RenderLeaf*& previous) override
    {
        timer->_passStart = timer->finishAndRead();
        bin->drawImplementation(renderInfo, previous);
        timer->_passEnd = timer->finishAndRead();
        timer->_passDrawn = true;
    }
    GpuPassTimer* timer;
};

struct BinCallbackInstaller : public osg::NodeCallback
{
    explicit BinCallbackInstaller(GpuPassTimer* timer)
        : timer(timer), drawCallback(new BinDrawCallback(timer))
    {
    }
    void operator()(osg::Node* node, osg::NodeVisitor* visitor) override
    {
        traverse(node, visitor);
        osgUtil::CullVisitor* cull = visitor->asCullVisitor();
        if (!cull || !cull->getCurrentRenderStage()) return;
        osgUtil::RenderBin::RenderBinList& bins = cull->getCurrentRenderStage()->getRenderBinList();
        auto bin = bins.find(timer->_binNumber);
        if (bin != bins.end()) bin->second->setDrawCallback(drawCallback.get());
    }
    GpuPassTimer* timer;
    osg::ref_ptr<BinDrawCallback> drawCallback;
};

GpuPassTimer::GpuPassTimer(int binNumber)
    : _binNumber(binNumber), _epoch(std::chrono::steady_clock::now())
{
}

void GpuPassTimer::install(osg::Camera& camera, osg::Node& timedSubgraph)
{
    camera.setInitialDrawCallback(new FrameStartCallback(this));
    camera.setFinalDrawCallback(new FrameEndCallback(this));
    timedSubgraph.addCullCallback(new BinCallbackInstaller(this));
}

} // namespace osgrt::bench
