#!/usr/bin/env python3
"""Tells whether an X11 window shows a drawn frame: reads the window's pixels from the server
(XGetImage on $DISPLAY) and counts those that are not black. osgViewer's window background is
black (GraphicsWindowX11 creates it with background pixel 0) and every frame clears it to a
colour, so one non-black pixel means the viewer has swapped a frame into it.

usage: x11-window-drawn.py WINDOW [--hash | --area X,Y,W,H]
Prints "WINDOW WxH: N of M pixels drawn". Exit status: 0 a frame is shown; 1 the window is
still black; 2 the window cannot be read (no display, no such window, not viewable yet).
With --area it reads only that rectangle of the window, and a frame is shown when more than
half of its pixels are not black: a nested compositor's window (weston on its X11 backend) is a
black desktop that may show a few pixels of something else, and a client's frame fills its area.
With --hash it prints only a SHA-1 of the window's pixels (what tests wait on to see that an
input changed the picture, or brought an earlier one back) and exits 0 if it could read them."""

import ctypes
import ctypes.util
import hashlib
import sys

Z_PIXMAP = 2
LSB_FIRST = 0
ALL_PLANES = 0xFFFFFFFF


class XImage(ctypes.Structure):
    # The leading fields of Xlib's struct _XImage, which are all this reads.
    _fields_ = [
        ("width", ctypes.c_int),
        ("height", ctypes.c_int),
        ("xoffset", ctypes.c_int),
        ("format", ctypes.c_int),
        ("data", ctypes.c_void_p),
        ("byte_order", ctypes.c_int),
        ("bitmap_unit", ctypes.c_int),
        ("bitmap_bit_order", ctypes.c_int),
        ("bitmap_pad", ctypes.c_int),
        ("depth", ctypes.c_int),
        ("bytes_per_line", ctypes.c_int),
        ("bits_per_pixel", ctypes.c_int),
    ]


def main():
    want_hash = sys.argv[2:] == ["--hash"]
    area = None
    if len(sys.argv) == 4 and sys.argv[2] == "--area":
        try:
            area = [int(v) for v in sys.argv[3].split(",")]
        except ValueError:
            area = []
    if (len(sys.argv) != 2 and not want_hash and area is None) or (area is not None and
                                                                   (len(area) != 4 or
                                                                    min(area) < 0)):
        print("usage: x11-window-drawn.py WINDOW [--hash | --area X,Y,W,H]", file=sys.stderr)
        return 2
    window = int(sys.argv[1], 0)
    name = ctypes.util.find_library("X11")
    if not name:
        print("x11-window-drawn: libX11 not found", file=sys.stderr)
        return 2
    x11 = ctypes.CDLL(name)
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x11.XGetGeometry.argtypes = [ctypes.c_void_p, ctypes.c_ulong] + [ctypes.c_void_p] * 7
    x11.XGetImage.restype = ctypes.POINTER(XImage)
    x11.XGetImage.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_int,
                              ctypes.c_uint, ctypes.c_uint, ctypes.c_ulong, ctypes.c_int]
    x11.XSync.argtypes = [ctypes.c_void_p, ctypes.c_int]

    # Xlib's default error handler exits the process; a window that is gone or not yet
    # viewable is an answer here, not a crash.
    errors = []
    handler_type = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p)
    handler = handler_type(lambda display, event: errors.append(1) or 0)
    x11.XSetErrorHandler(handler)

    display = x11.XOpenDisplay(None)
    if not display:
        print("x11-window-drawn: cannot open the display", file=sys.stderr)
        return 2
    root = ctypes.c_ulong()
    x, y = ctypes.c_int(), ctypes.c_int()
    width, height, border, depth = (ctypes.c_uint() for _ in range(4))
    ok = x11.XGetGeometry(display, window, ctypes.byref(root), ctypes.byref(x), ctypes.byref(y),
                          ctypes.byref(width), ctypes.byref(height), ctypes.byref(border),
                          ctypes.byref(depth))
    x11.XSync(display, 0)
    if not ok or errors:
        print("x11-window-drawn: no window %s" % sys.argv[1], file=sys.stderr)
        return 2
    left, top, wide, high = area if area else (0, 0, width.value, height.value)
    if left + wide > width.value or top + high > height.value or not wide or not high:
        print("x11-window-drawn: area %s is not inside window %s (%dx%d)" %
              (sys.argv[3], sys.argv[1], width.value, height.value), file=sys.stderr)
        return 2
    image = x11.XGetImage(display, window, left, top, wide, high, ALL_PLANES, Z_PIXMAP)
    x11.XSync(display, 0)
    if not image or errors:
        print("x11-window-drawn: cannot read window %s (not viewable?)" % sys.argv[1],
              file=sys.stderr)
        return 2
    img = image.contents
    step = img.bits_per_pixel // 8
    if step < 1:
        print("x11-window-drawn: %d bits per pixel" % img.bits_per_pixel, file=sys.stderr)
        return 2
    data = ctypes.string_at(img.data, img.bytes_per_line * img.height)
    # Only the depth's bits are colour: a 24-bit visual's 32-bit pixels carry an unused byte.
    colour_bits = (1 << img.depth) - 1
    order = "little" if img.byte_order == LSB_FIRST else "big"
    if want_hash:
        rows = hashlib.sha1()
        for row in range(img.height):
            rows.update(data[row * img.bytes_per_line:row * img.bytes_per_line + img.width * step])
        print(rows.hexdigest())
        return 0
    drawn = 0
    for row in range(img.height):
        line = data[row * img.bytes_per_line:row * img.bytes_per_line + img.width * step]
        drawn += sum(1 for s in range(0, len(line), step)
                     if int.from_bytes(line[s:s + step], order) & colour_bits)
    print("%s %dx%d: %d of %d pixels drawn" % (sys.argv[1], img.width, img.height, drawn,
                                              img.width * img.height))
    if area:
        return 0 if 2 * drawn > img.width * img.height else 1
    return 0 if drawn else 1


if __name__ == "__main__":
    sys.exit(main())
