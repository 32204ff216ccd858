#!/usr/bin/env python3
"""Writes the seed corpus of every fuzz target, one folder per target (tests/fuzz/corpus/ in the
repository is its output): valid datagrams of each codec and message (the lar-text ones in the
exact text of protocols/lar-text.md), the shipped JSON files and the bad-input fixtures of each
loader, logs laid out as docs/log-format.md says, RefBox messages and scripts.
Usage: make_fuzz_corpus.py [DIR]   (default: tests/fuzz/corpus)"""
import glob
import json
import os
import struct
import sys
import zlib

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "tests", "fuzz", "corpus")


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


# The JSON loaders: what ships, and the fixtures that must be refused.
def copy(target, pattern):
    for path in sorted(glob.glob(os.path.join(root, pattern), recursive=True)):
        with open(path, "rb") as f:
            put(target + "/" + os.path.basename(path), f.read())


put("json/object", '{"a": [1, -2.5e3, true, null, "x\\u00e9\\n"], "b": {}}')
put("json/deep", "[" * 40 + "]" * 40)
put("json/numbers", "[0, -0, 1e308, -1e-308, 123456789012345678901234567890, 0.1]")
copy("json", "config/strategy.json")
copy("situation", "config/situations/*.json")
copy("situation", "tests/data/situations/*")
copy("strategy_config", "config/strategy.json")
copy("strategy_config", "tests/data/configs/*.json")
copy("game_tree", "trees/game.json")
copy("game_tree", "tests/data/trees/valid_game.json")
copy("game_tree", "tests/data/trees/missing_otherwise.json")
copy("player_tree", "trees/player.json")
copy("player_tree", "tests/data/trees/weight_out_of_range.json")
copy("formations", "config/formations.json")
copy("formations", "tests/data/formations/*.json")
copy("network_config", "config/network/*.json")
copy("network_config", "tests/data/network/*.json")
copy("manifest", "maps/*/*.json")
copy("manifest", "plugins/conditions/*/*.json")
copy("weights", "config/weights-default.json")
copy("weights", "tests/data/weights/*.json")

# Logs (docs/log-format.md): the preamble, then records of u32 length, body, u32 CRC.
def record(kind, body, direction=0, channel=0, robot=0, time_us=0):
    b = struct.pack("<BBBBHHq", kind, direction, channel, 0, robot, 0, time_us) + body
    head = struct.pack("<I", len(b)) + b
    return head + struct.pack("<I", zlib.crc32(head) & 0xFFFFFFFF)


header = json.dumps({"format": 1, "pbs_version": "0.1.0", "git_commit": "0123456789ab",
                     "started_utc": "2026-12-13T08:30:00Z",
                     "strategy_config": {"path": "", "text": ""},
                     "network_config": {"path": "", "text": ""}, "note": "pbs station"})
decision = json.dumps({"time": 0.04, "phase": "play", "play": None, "game_tree":
                       {"leaf": "!Ball/KnownBall/Free", "path": ["!Ball"], "skills": ["Defend"]},
                       "robots": [{"id": 1, "skill": "Defend", "skill_id": 6,
                                   "args": [0, 0, 0, 0, 0, 0, 0], "target": [-10, 0]},
                                  {"id": 2, "skill": "Attack", "skill_id": 2,
                                   "args": [1, 2, 0, 0, 0, 0, 0], "target": None}],
                       "cover": [], "refbox_events": 0,
                       "timing_us": {"total": 90}})
put("log_header/header", header)
put("log_header/minimal", '{"format": 1, "pbs_version": "0.1.0", "git_commit": "unknown"}')
put("decision/decision", decision)
put("decision/array", "[]")
log = b"PBSLOG" + struct.pack("<H", 1) + record(1, header.encode())
log += record(3, b'{"command":"START","targetTeam":""}', direction=1, time_us=1000)
log += record(2, native(1, 1, 43, struct.pack("<BhhhBhhBBB", 0, 0, 0, 0, 3, 0, 0, 0, 0, 0)),
              direction=1, channel=1, robot=1, time_us=2000)
log += record(5, b'{"bad_magic": 12}', direction=1, channel=1, robot=2, time_us=2500)
log += record(4, decision.encode(), time_us=40000)
log += record(2, b"\x00\x01", direction=2, channel=1, robot=1, time_us=41000)
put("log_reader/match", log)
put("log_reader/torn", log[:-7])

# The RefBox: the framer's first byte says where the stream is cut into reads.
messages = [b'{"command":"WELCOME","targetTeam":"224.16.32.127"}',
            b'{"command":"KICKOFF","targetTeam":"224.16.32.127"}', b'{"command":"START","targetTeam":""}',
            b'{"command":"SUBSTITUTION","targetTeam":"224.16.32.126","robotID":3}', b"  "]
put("refbox_framer/stream", b"\x07" + b"\x00".join(messages) + b"\x00")
put("refbox_framer/partial", b"\x01" + messages[0][:20])
for i, m in enumerate(messages[:4]):
    put("refbox_parser/message%d" % i, m)
put("refbox_parser/world_state",
    '{"type":"worldstate","teamName":"PBS","intention":"Defend","ageMs":40,"robots":[{"id":1,'
    '"pose":[-10.5,0,0],"targetPose":[-10.5,0,0],"velocity":[0,0,0],"intention":"Defend",'
    '"batteryLevel":81.0,"ballEngaged":0}],"balls":[],"obstacles":[]}')
put("refbox_script/script", "# a set piece\nKICKOFF ours\nwait 0.5\nSTART\nGOAL theirs\n"
    "SUBSTITUTION ours 3\nraw {\"command\":\"STOP\",\"targetTeam\":\"\"}\nEND_GAME\n")
