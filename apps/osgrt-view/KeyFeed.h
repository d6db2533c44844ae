#ifndef OSGRT_VIEW_KEYFEED_H
#define OSGRT_VIEW_KEYFEED_H

#include <osgGA/EventQueue>

#include <string>

namespace osgrt
{

/** Keys read from a file or FIFO (--keys-from), for display servers without input devices:
 * weston's headless backend has no seat, so nothing can type into a window there. Each byte
 * is one key, pressed and released in OSG's event queue as if typed (ESC, 0x1b, is Escape);
 * the reads never block, so the frame loop runs on while the writer is silent.*/
class KeyFeed
{
public:
    /** error says why when the file cannot be opened.*/
    bool open(const std::string& path, std::string& error);
    ~KeyFeed();
    /** Queues every key that has arrived since the last call.*/
    void poll(osgGA::EventQueue& queue);

private:
    int _fd = -1;
};

} // namespace osgrt

#endif
