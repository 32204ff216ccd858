#!/usr/bin/env python3
"""`pbs station` on the lar-sim preset drives the seed team's robots as their own programs behave:
robot 1 a Go robot in normal running, robot 2 a Go robot at start-up (no team entries: its
vision does not run yet), robot 3 a Go robot started outside a git checkout (empty commit),
robot 4 a Webots V5 controller with no robot in view, robot 5 one with robots in view. Every one
must connect and be sent commands with a skill within 1 s of starting, and none may send a
datagram the station drops as undecodable.

usage: test_station_with_seed_robots.py PBS LAR_SIM_PRESET
"""

import json
import os
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lar_test_util import Child, shifted_preset, temp_dir  # noqa: E402
from seed_peers import GoRobot, WebotsV5  # noqa: E402

UNDECODABLE = {"truncated", "oversized", "malformed", "not_a_number", "not_finite",
               "out_of_range", "wrong_sender", "wrong_robot", "bad_type"}


def main(pbs, preset):
    config_path, offset, _ = shifted_preset(preset, temp_dir())
    station = Child([pbs, "station", "--network", config_path, "--no-refbox", "--no-log",
                     "--loopback-only", "--json", "--duration", "6"])
    # The first status line comes a second after the station started ticking.
    if not station.first_line.wait(20) or station.proc.poll() is not None:
        print("the station did not start:", station.stderr)
        return 1
    peers = {
        1: GoRobot(1, base=2, offset=offset),
        2: GoRobot(2, base=2, offset=offset, start_up=True),
        3: GoRobot(3, base=2, offset=offset, commit=""),
        4: WebotsV5(4, offset=offset),
        5: WebotsV5(5, offset=offset, robots_in_view=True),
    }
    names = {1: "Go robot", 2: "Go robot at start-up", 3: "Go robot without a commit",
             4: "Webots V5, nobody in view", 5: "Webots V5, robots in view"}
    t0 = time.monotonic()
    for p in peers.values():
        p.start()
    time.sleep(3.5)
    for p in peers.values():
        p.close()
    code = station.wait(30)
    failures = []
    if code != 0:
        failures.append("pbs station exited %d: %s" % (code, station.stderr))
    statuses = [json.loads(l) for l in station.lines if l.startswith("{")]
    if not statuses:
        failures.append("no status from the station")
    last = {r["id"]: r for r in statuses[-1]["robots"]} if statuses else {}
    for n, p in peers.items():
        commands = p.skill_commands()
        if not commands:
            failures.append("robot %d (%s): no command with a skill" % (n, names[n]))
            continue
        first = commands[0][0] - t0
        if first > 1.0:
            failures.append("robot %d (%s): first command after %.2f s" % (n, names[n], first))
        if getattr(p, "bad_commands", []):
            failures.append("robot %d (%s): %s" % (n, names[n], p.bad_commands[0]))
        r = last.get(n, {})
        bad = {k: v for k, v in r.get("drops", {}).items() if k in UNDECODABLE}
        if bad:
            failures.append("robot %d (%s): the station dropped %s" % (n, names[n], bad))
        if r.get("accepted", 0) == 0:
            failures.append("robot %d (%s): no report accepted" % (n, names[n]))
        print("robot %d (%s): first command %.3f s, %d commands, %d sent, station: %s" %
              (n, names[n], first, len(commands), p.sent,
               {k: r.get(k) for k in ("state", "accepted", "drops")}))
    # The Go robot at start-up does not know where it is: it is told to stand still.
    if peers[2].skill_commands() and any(v[0] != 0 for _, v in peers[2].skill_commands()):
        failures.append("robot 2 (start-up) was sent a skill other than Stop")
    # The Webots controllers answered the start command before anything else.
    for n in (4, 5):
        if peers[n].starts == 0:
            failures.append("robot %d: never received the start command" % n)
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
