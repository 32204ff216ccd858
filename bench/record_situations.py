#!/usr/bin/python3
"""Situations recorded from a match log, for the benchmarks: the world of every Nth decision
record of a `.pbslog` (docs/log-format.md) while the game is played, as JSON Lines that
`pbs eval` reads.

  record_situations.py LOG [--every N] [--limit M] > situations.jsonl

`pbs match --seed S --log LOG` makes such a log; bench/situations/match-5v5.jsonl came from
`pbs match --seed 5 --log m5.pbslog` (a 20-minute self-play match) with --every 150 (one
situation every 6 s of play).
"""
import json
import struct
import sys
import zlib


def records(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:6] != b"PBSLOG":
        sys.exit(f"{path}: not a PBS log (no PBSLOG preamble)")
    at = 8
    while at + 4 <= len(data):
        (n,) = struct.unpack_from("<I", data, at)
        if n < 16 or at + 8 + n > len(data):
            return
        body = data[at + 4:at + 4 + n]
        (crc,) = struct.unpack_from("<I", data, at + 4 + n)
        if zlib.crc32(data[at:at + 4] + body) != crc:
            sys.exit(f"{path}: record at byte {at}: CRC does not match")
        yield body[0], body[16:]
        at += 8 + n


def main():
    args = sys.argv[1:]
    if not args or args[0].startswith("-"):
        sys.exit(__doc__)
    path, every, limit = args[0], 75, None
    for i, a in enumerate(args[1:]):
        if a == "--every":
            every = int(args[i + 2])
        elif a == "--limit":
            limit = int(args[i + 2])
    count = played = 0
    for kind, payload in records(path):
        if kind != 4:  # decision records only
            continue
        d = json.loads(payload)
        if d.get("phase") != "playing":
            continue
        played += 1
        if played % every:
            continue
        print(json.dumps(d["world"], separators=(",", ":")))
        count += 1
        if limit and count >= limit:
            break


if __name__ == "__main__":
    main()
