#include "headless/GLErrorCounter.h"

#include <cstdio>
#include <cstring>

namespace osgrt
{

namespace
{

// Every GL error message of osg::State::checkGLErrors() contains this phrase.
const char* const glErrorPhrase = "detected OpenGL error";

unsigned int countOccurrences(const char* text, const char* phrase)
{
    unsigned int count = 0;
    const size_t length = std::strlen(phrase);
    for (const char* at = std::strstr(text, phrase); at; at = std::strstr(at + length, phrase))
        ++count;
    return count;
}

} // namespace

GLErrorCounter::GLErrorCounter(osg::NotifySeverity forwardLevel)
    : _forwardLevel(forwardLevel), _count(0), _previousLevel(forwardLevel), _installed(false)
{
}

GLErrorCounter::~GLErrorCounter() {}

void GLErrorCounter::notify(osg::NotifySeverity severity, const char* message)
{
    if (!message) return;
    const unsigned int errors = countOccurrences(message, glErrorPhrase);
    _count += errors;
    if (errors > 0 || severity <= _forwardLevel)
    {
        std::fputs(message, stderr);
        std::fflush(stderr);
    }
}

void GLErrorCounter::install()
{
    if (_installed) return;
    _previousHandler = osg::getNotifyHandler();
    _previousLevel = osg::getNotifyLevel();
    osg::setNotifyHandler(this);
    if (_previousLevel < osg::NOTICE) osg::setNotifyLevel(osg::NOTICE);
    _installed = true;
}

void GLErrorCounter::uninstall()
{
    if (!_installed) return;
    osg::setNotifyLevel(_previousLevel);
    osg::setNotifyHandler(_previousHandler.get());
    _previousHandler = 0;
    _installed = false;
}

osg::ref_ptr<GLErrorCounter> installGLErrorCounter()
{
    osg::ref_ptr<GLErrorCounter> counter = new GLErrorCounter(osg::getNotifyLevel());
    counter->install();
    return counter;
}

} // namespace osgrt
