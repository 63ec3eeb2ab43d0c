"""png_check.py PNG WIDTH HEIGHT — decode an 8-bit RGB/RGBA PNG with zlib only (no PIL) and
check its size and that it is not blank: at least 2 % of the pixels differ from the
background (the top-left pixel) and at least 8 distinct colours appear. Exit 1 on failure."""
import struct
import sys
import zlib


def decode(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, w = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype in (2, 6), f"unsupported PNG depth {depth} type {ctype}"
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(h):
        f = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + ((a + b) >> 1)) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, bpp, rows


def main():
    path, want_w, want_h = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    w, h, bpp, rows = decode(path)
    if (w, h) != (want_w, want_h):
        sys.exit(f"png_check: {path} is {w}x{h}, want {want_w}x{want_h}")
    bg = rows[0][:3]
    diff, colours = 0, set()
    for r in rows[::4]:
        for x in range(0, w * bpp, 4 * bpp):
            px = r[x:x + 3]
            colours.add(px)
            diff += px != bg
    total = len(rows[::4]) * len(range(0, w * bpp, 4 * bpp))
    frac = diff / total
    if frac < 0.02 or len(colours) < 8:
        sys.exit(f"png_check: {path} looks blank ({100 * frac:.2f} % non-background, "
                 f"{len(colours)} colours)")
    print(f"png_check: {w}x{h}, {100 * frac:.1f} % non-background, {len(colours)} colours")


if __name__ == "__main__":
    main()
