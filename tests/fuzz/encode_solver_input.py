#!/usr/bin/env python3
"""Writes an input for fuzz_solver from the decoder's choices, for hand-made reproducers.

FuzzedDataProvider takes integers from the end of the input, most significant byte first, so
the values are laid out in the order the harness reads them and the whole is reversed.

    encode_solver_input.py OUT u8:200 u8:1 u8:9 u16:12345 ...

Each argument is TYPE:VALUE with TYPE one of u8, u16, i16, u64 (in the order fuzz_solver.cpp
reads them: see its decoding functions).
"""
import struct
import sys


def encode(items):
    stream = bytearray()
    for item in items:
        kind, value = item.split(":", 1)
        v = int(value, 0)
        if kind == "u8":
            stream += struct.pack(">B", v)
        elif kind == "u16":
            stream += struct.pack(">H", v)
        elif kind == "i16":
            stream += struct.pack(">H", v + 32768)  # stored as the offset from the minimum
        elif kind == "u64":
            stream += struct.pack(">Q", v)
        else:
            raise SystemExit(f"unknown type {kind!r}")
    return bytes(reversed(stream))


if __name__ == "__main__":
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    with open(sys.argv[1], "wb") as f:
        f.write(encode(sys.argv[2:]))
