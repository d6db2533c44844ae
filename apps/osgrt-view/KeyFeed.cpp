#include "KeyFeed.h"

#include <osgGA/GUIEventAdapter>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace osgrt
{

bool KeyFeed::open(const std::string& path, std::string& error)
{
    _fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK);
    if (_fd < 0)
    {
        error = "cannot open --keys-from '" + path + "': " + std::strerror(errno);
        return false;
    }
    return true;
}

KeyFeed::~KeyFeed()
{
    if (_fd >= 0) ::close(_fd);
}

void KeyFeed::poll(osgGA::EventQueue& queue)
{
    if (_fd < 0) return;
    char bytes[64];
    ssize_t count = 0;
    while ((count = ::read(_fd, bytes, sizeof(bytes))) > 0)
        for (ssize_t i = 0; i < count; ++i)
        {
            const int key = bytes[i] == '\x1b' ? int(osgGA::GUIEventAdapter::KEY_Escape)
                                               : int(static_cast<unsigned char>(bytes[i]));
            queue.keyPress(key);
            queue.keyRelease(key);
        }
}

} // namespace osgrt
