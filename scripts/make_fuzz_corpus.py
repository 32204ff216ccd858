#!/usr/bin/env python3
"""Writes seed inputs for the robot-link fuzz targets: valid datagrams of each codec and message
(the lar-text ones in the exact text of protocols/lar-text.md). Usage: make_fuzz_corpus.py DIR"""
import os
import struct
import sys
import zlib

out = sys.argv[1] if len(sys.argv) > 1 else "fuzz-corpus"


def put(name, data):
    os.makedirs(os.path.join(out, os.path.dirname(name)), exist_ok=True)
    with open(os.path.join(out, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def native(msg_type, robot, seq, payload):
    body = b"PB" + struct.pack("<BBBI", 1, msg_type, robot, seq) + payload
    return body + struct.pack("<I", zlib.crc32(body) & 0xFFFFFFFF)


def seen(x_cm, y_cm, conf):
    return struct.pack("<I", (x_cm & 0xFFF) | ((y_cm & 0xFFF) << 12) | (conf << 24))


diag = struct.pack("<BBBBBHhhHhhHHhBBBhhBHIH", 48, 47, 180, 176, 194, 18200, 4000, -500, 27000,
                   12000, 11800, 30, 40, 3500, 0, 46, 34, 5100, 4800, 126, 132, 0xA1B2C3D, 160)
fixed = struct.pack("<BhhhBhhBBB", 1 | 4, -4203, 1100, 15708, 3, -300, 1525, 222, 1, 1)
put("native_report/full", native(1, 1, 42, fixed + seen(-85, 230, 153) + seen(100, 50, 200) + diag))
put("native_report/light", native(1, 1, 43, struct.pack("<BhhhBhhBBB", 0, 0, 0, 0, 3, 0, 0, 0, 0, 0)))
put("native_command/kick", native(2, 1, 7, struct.pack("<BB5h", 3, 1 | 2 | (5 << 2), 4000, 1000, 1000, 200, -100)))
put("native_command/stop", native(2, 1, 8, struct.pack("<BB", 0, 0)))
gains = struct.pack("<11f", *[0.5 * i for i in range(11)])
put("native_pid/get", native(16, 1, 0, b""))
put("native_pid/set", native(17, 1, 0, b"\x02" + gains))
put("native_pid/save", native(18, 1, 0, b""))
put("native_pid/gains", native(19, 1, 0, gains * 7))
put("native_pid/ack", native(20, 1, 0, b"\x02" + gains))

put("lar_text_report/example",
    "[152.5,-30,87,-11,155,3];[[-420.3,110,0,90,0,0],[230,-85,60,0,-20,245],];[];"
    "[24,23,90,88,97,182,40,-5,270,120,118,3,4,35,0];[23,51,17,48,-63,33,a1b2c3d,42,40]")
put("lar_text_report/webots",
    "[152.5, -30, 87, -11, 155, 3, 0.25]; [[-420.3, 110, 0, 90, 0, 0], [230, -85, 60, 0, -20, 245]]; "
    "[[10, 20, 100, 0, 0, 0]]; [24, 23, 90, 88, 97, 182, 40, -5, 270, 120, 118, 3, 4, 35, 0]; "
    "[23, 51, 17, 48, 63, 33, 'a1b2c3d', 0, 40]")
put("lar_text_command/move", "[1, 350, -120, 1, 20, 30, 0, 2]")
put("lar_text_command/control", "[7, 10, -20, 90, 2, 0, 0, 0]")
put("lar_text_pid/get", "68")
put("lar_text_pid/save", "69")
put("lar_text_pid/set", "3[1, 0.5, 0.125, 2, 3, 4, 5, 6, 7, 8, -9.75]")
put("lar_text_pid/gains", "[" + ", ".join(str(i / 4) for i in range(77)) + "]")
