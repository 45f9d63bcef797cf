"""A PNG read back with nothing but zlib: its size and its pixels, for tests that check a picture
is what it says (PIL is not a dependency). Handles the 8-bit RGB and RGBA images cairo writes."""
import struct
import zlib

SIGNATURE = b"\x89PNG\r\n\x1a\n"


class Png:
    def __init__(self, width, height, channels, rows):
        self.width, self.height, self.channels, self.rows = width, height, channels, rows

    def colours(self, step=1):
        """The set of distinct RGB colours, every `step`-th pixel of every `step`-th row."""
        seen = set()
        c = self.channels
        for row in self.rows[::step]:
            for i in range(0, self.width * c, c * step):
                seen.add(bytes(row[i:i + 3]))
        return seen

    def fraction_not_white(self, step=2):
        total = other = 0
        c = self.channels
        for row in self.rows[::step]:
            for i in range(0, self.width * c, c * step):
                total += 1
                other += row[i:i + 3] != b"\xff\xff\xff"
        return other / total


def _chunks(data):
    at = len(SIGNATURE)
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        yield kind, data[at + 8:at + 8 + length]
        at += 12 + length


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else (b if pb <= pc else c)


def _unfilter(kind, line, previous, bpp):
    if kind == 0:
        return line
    out = bytearray(line)
    n = len(out)
    if kind == 1:
        for i in range(bpp, n):
            out[i] = (out[i] + out[i - bpp]) & 0xFF
    elif kind == 2:
        for i in range(n):
            out[i] = (out[i] + previous[i]) & 0xFF
    elif kind == 3:
        for i in range(n):
            left = out[i - bpp] if i >= bpp else 0
            out[i] = (out[i] + ((left + previous[i]) >> 1)) & 0xFF
    elif kind == 4:
        for i in range(n):
            left = out[i - bpp] if i >= bpp else 0
            upper_left = previous[i - bpp] if i >= bpp else 0
            out[i] = (out[i] + _paeth(left, previous[i], upper_left)) & 0xFF
    else:
        raise ValueError("unknown PNG filter %d" % kind)
    return bytes(out)


def read_png(path):
    data = open(path, "rb").read()
    if not data.startswith(SIGNATURE):
        raise ValueError(path + ": not a PNG (signature)")
    header, compressed = None, b""
    for kind, body in _chunks(data):
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            compressed += body
    width, height, depth, colour_type, _, _, interlace = header
    channels = {2: 3, 6: 4}.get(colour_type)
    if depth != 8 or channels is None or interlace != 0:
        raise ValueError("%s: depth %d, colour type %d, interlace %d: not read here"
                         % (path, depth, colour_type, interlace))
    raw = zlib.decompress(compressed)
    stride = width * channels
    rows, previous = [], bytes(stride)
    for y in range(height):
        at = y * (stride + 1)
        previous = _unfilter(raw[at], raw[at + 1:at + 1 + stride], previous, channels)
        rows.append(previous)
    return Png(width, height, channels, rows)
