#!/usr/bin/env python3
"""Sends an X11 window what a window manager or a file manager would, which xdotool cannot:

  x11-window-message.py close WINDOW       WM_PROTOCOLS/WM_DELETE_WINDOW, the close button
  x11-window-message.py drop WINDOW PATH   drags PATH onto the window's centre and drops it,
                                           as an XDND (version 5) source offering text/uri-list

For the drop it plays the source's part of the protocol: XdndEnter, XdndPosition, waits for the
window's XdndStatus to accept, XdndDrop, answers the window's request for the selection with
"file://PATH" (percent-encoded), and waits for XdndFinished. Every wait is bounded (20 s).
Exit status: 0 done; 1 the window did not take part (no status, refused, no request, not
finished); 2 bad usage or no display."""

import sys
import time
import urllib.parse

from Xlib import X, display
from Xlib.protocol import event

WAIT_S = 20


def client_message(disp, target, type_name, data):
    message = event.ClientMessage(window=target, client_type=disp.intern_atom(type_name),
                                  data=(32, (data + [0] * 5)[:5]))
    target.send_event(message, event_mask=X.NoEventMask)
    disp.flush()


def close(disp, target):
    client_message(disp, target, "WM_PROTOCOLS", [disp.intern_atom("WM_DELETE_WINDOW"), X.CurrentTime])
    print("x11-window-message: sent WM_DELETE_WINDOW")
    return 0


def drop(disp, target, path):
    root = disp.screen().root
    source = root.create_window(0, 0, 1, 1, 0, X.CopyFromParent)
    uri_list = disp.intern_atom("text/uri-list")
    selection = disp.intern_atom("XdndSelection")
    source.set_selection_owner(selection, X.CurrentTime)
    geometry = target.get_geometry()
    centre = root.translate_coords(target, geometry.width // 2, geometry.height // 2)
    client_message(disp, target, "XdndEnter", [source.id, 5 << 24, uri_list])
    client_message(disp, target, "XdndPosition",
                   [source.id, 0, (centre.x << 16) | centre.y, X.CurrentTime,
                    disp.intern_atom("XdndActionCopy")])
    data = ("file://" + urllib.parse.quote(path) + "\r\n").encode()
    stage = "XdndStatus"
    end = time.time() + WAIT_S
    while time.time() < end:
        if not disp.pending_events():
            time.sleep(0.05)
            continue
        ev = disp.next_event()
        if ev.type == X.ClientMessage and ev.client_type == disp.intern_atom("XdndStatus"):
            if not ev.data[1][1] & 1:
                print("x11-window-message: the window refused the drop (XdndStatus)")
                return 1
            if stage == "XdndStatus":
                client_message(disp, target, "XdndDrop", [source.id, 0, X.CurrentTime])
                stage = "SelectionRequest"
        elif ev.type == X.SelectionRequest:
            ev.requestor.change_property(ev.property, ev.target, 8, data)
            notify = event.SelectionNotify(time=ev.time, requestor=ev.requestor,
                                           selection=ev.selection, target=ev.target,
                                           property=ev.property)
            ev.requestor.send_event(notify, event_mask=X.NoEventMask)
            disp.flush()
            stage = "XdndFinished"
        elif ev.type == X.ClientMessage and ev.client_type == disp.intern_atom("XdndFinished"):
            print("x11-window-message: dropped %s (%s)" % (path, data.decode().strip()))
            return 0
    print("x11-window-message: no %s from the window within %d s" % (stage, WAIT_S))
    return 1


def main():
    if len(sys.argv) < 3 or (sys.argv[1], len(sys.argv)) not in (("close", 3), ("drop", 4)):
        print(__doc__, file=sys.stderr)
        return 2
    try:
        disp = display.Display()
    except Exception as error:  # the display's error types vary; any means no display
        print("x11-window-message: cannot open the display: %s" % error, file=sys.stderr)
        return 2
    target = disp.create_resource_object("window", int(sys.argv[2], 0))
    if sys.argv[1] == "close":
        return close(disp, target)
    return drop(disp, target, sys.argv[3])


if __name__ == "__main__":
    sys.exit(main())
