#!/usr/bin/python3
"""Compares two skillbridge checkpoints (.sbck) record by record, bit for bit.

    scripts/checkpoint_diff.py A.sbck B.sbck [--ignore NAME ...]

Reads the format of src/rl/checkpoint.h (magic, version, records, CRC-32) without the
skillbridge binary. Prints each record that differs (or exists in one file only) and exits 1 if
any does, 0 if all compared records are identical. `--ignore` skips records by name; the
default skips `counters.wall_s`, the training wall-clock, which no two runs share.
"""
import argparse
import struct
import sys
import zlib

MAGIC = b"SBCKPT\r\n"
TYPES = {1: "string", 2: "i64", 3: "u64", 4: "f64"}


def read_records(path):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        sys.exit(f"checkpoint_diff.py: {path}: {e.strerror}")
    if len(data) < 20 or data[:8] != MAGIC:
        sys.exit(f"checkpoint_diff.py: {path}: not a skillbridge checkpoint (bad magic or size)")
    (crc,) = struct.unpack_from("<I", data, len(data) - 4)
    if zlib.crc32(data[:-4]) != crc:
        sys.exit(f"checkpoint_diff.py: {path}: checksum mismatch (truncated or corrupt)")
    _version, count = struct.unpack_from("<II", data, 8)
    pos, records = 16, {}
    for _ in range(count):
        (name_len,) = struct.unpack_from("<I", data, pos)
        pos += 4
        name = data[pos:pos + name_len].decode()
        pos += name_len
        kind, n = struct.unpack_from("<BQ", data, pos)
        pos += 9
        start = pos
        if kind == 1:
            for _ in range(n):
                (length,) = struct.unpack_from("<I", data, pos)
                pos += 4 + length
        elif kind in (2, 3, 4):
            pos += 8 * n
        else:
            sys.exit(f"checkpoint_diff.py: {path}: field '{name}': unknown type {kind}")
        records[name] = (TYPES[kind], n, data[start:pos])
    return records


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--ignore", nargs="*", default=["counters.wall_s"])
    args = ap.parse_args()
    a, b = read_records(args.a), read_records(args.b)
    differ = 0
    for name in sorted(set(a) | set(b)):
        if name in args.ignore:
            continue
        if name not in a or name not in b:
            print(f"{name}: only in {args.a if name in a else args.b}")
            differ += 1
        elif a[name] != b[name]:
            print(f"{name}: {a[name][0]}[{a[name][1]}] differs")
            differ += 1
    compared = len((set(a) | set(b)) - set(args.ignore))
    print(f"{compared - differ} of {compared} records identical"
          + (f" (ignored: {', '.join(args.ignore)})" if args.ignore else ""))
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
