# onionBTF reading and writing in numpy (docs/formats.md), for study prototypes that work on the whole
# texel x sample matrix (transform_coding.py). Reads f16/f32 files into float32 (T, S, C); writes f32
# values under a source file's header, with the CRC of every block, atomically (temp file + rename).
import os
import struct
import zlib

import numpy as np


class R:
    def __init__(self, b):
        self.b, self.o = b, 0

    def u8(self):
        v = self.b[self.o]; self.o += 1; return v

    def u32(self):
        v = struct.unpack_from("<I", self.b, self.o)[0]; self.o += 4; return v

    def f32(self):
        v = struct.unpack_from("<f", self.b, self.o)[0]; self.o += 4; return v

    def s(self):
        n = self.u32(); v = self.b[self.o:self.o + n].decode(); self.o += n; return v

    def f64s(self):
        n = self.u32(); v = np.frombuffer(self.b, "<f8", n, self.o); self.o += 8 * n; return v


def read(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"BTFCUTOB":
        raise ValueError(f"{path}: not an onionBTF (magic {data[:8]!r})")
    h = struct.unpack_from("<I", data, 12)[0]
    r = R(data[24:24 + h])
    name, source = r.s(), r.s()
    w, hgt, ch = r.u32(), r.u32(), r.u32()
    names = [r.s() for _ in range(ch)]
    cs = r.s(); dr = r.u8()
    typ, transfer, gamma = r.u8(), r.u8(), r.f32()
    grids = [r.f64s() for _ in range(4)]
    resampler = r.s(); sv, sl, tpb = r.u32(), r.u32(), r.u32()
    S = int(np.prod([len(g) for g in grids]))
    dt = {1: "<f2", 2: "<f4"}[typ]
    per = S * ch * np.dtype(dt).itemsize
    T = w * hgt
    out = np.empty((T, S * ch), np.float32)
    o = 24 + h
    t = 0
    while t < T:
        n = min(tpb, T - t)
        out[t:t + n] = np.frombuffer(data, dt, n * S * ch, o).reshape(n, S * ch)
        o += n * per + 4
        t += n
    if o != len(data):
        raise ValueError(f"{path}: {len(data)} bytes, the header implies {o}")
    return dict(x=out.reshape(T, S, ch), width=w, height=hgt, grids=[len(g) for g in grids], hdr=dr,
                source_views=sv, source_lights=sl, names=names)


def write_like(src, dst, values):
    """values (T, S, C) float32 under src's header (which must say f32, as the Resampler writes)."""
    with open(src, "rb") as f:
        head = f.read(24)
        header = head + f.read(struct.unpack_from("<I", head, 12)[0])
    per_block = struct.unpack_from("<I", header, len(header) - 4)[0]
    blocks = -(-values.shape[0] // per_block)
    if os.path.getsize(src) != len(header) + values.size * 4 + 4 * blocks:
        raise ValueError(f"{src}: not an f32 onionBTF of {values.shape} values")
    tmp = f"{os.path.dirname(os.path.abspath(dst))}/.{os.path.basename(dst)}.tmp.{os.getpid()}"
    with open(tmp, "wb") as f:
        f.write(header)
        for t in range(0, values.shape[0], per_block):
            block = np.ascontiguousarray(values[t:t + per_block], dtype="<f4").tobytes()
            f.write(block)
            f.write(struct.pack("<I", zlib.crc32(block)))
    os.replace(tmp, dst)
