#ifndef OSGRT_HEADLESS_GLERRORCOUNTER_H
#define OSGRT_HEADLESS_GLERRORCOUNTER_H

#include <osg/Notify>
#include <osg/ref_ptr>

#include <atomic>

namespace osgrt
{

/** An osg::NotifyHandler that counts the "detected OpenGL error" warnings osg::State prints
 * when State::setCheckForGLErrors(osg::State::ONCE_PER_ATTRIBUTE) is on, and writes messages
 * to stderr.
 *
 * OSG reports some of these errors at NOTICE severity (State::checkGLErrors(str1, str2)), which
 * a notify level of WARN would swallow before any handler sees them. So while installed the
 * counter raises OSG's notify level to at least NOTICE, counts every GL error message, and
 * forwards every message the caller's original level would have shown, plus all GL error
 * messages whatever their severity.*/
class GLErrorCounter : public osg::NotifyHandler
{
public:
    /** forwardLevel: the most verbose severity still written to stderr.*/
    explicit GLErrorCounter(osg::NotifySeverity forwardLevel);

    virtual void notify(osg::NotifySeverity severity, const char* message);

    unsigned int getCount() const { return _count.load(); }
    void reset() { _count.store(0); }

    /** Makes this the notify handler, remembering the previous handler and level.*/
    void install();
    /** Restores the handler and notify level that were in place before install().*/
    void uninstall();

protected:
    virtual ~GLErrorCounter();

    osg::NotifySeverity _forwardLevel;
    std::atomic<unsigned int> _count;
    osg::ref_ptr<osg::NotifyHandler> _previousHandler;
    osg::NotifySeverity _previousLevel;
    bool _installed;
};

/** Creates a counter forwarding what the current notify level shows, and installs it.*/
osg::ref_ptr<GLErrorCounter> installGLErrorCounter();

} // namespace osgrt

#endif
