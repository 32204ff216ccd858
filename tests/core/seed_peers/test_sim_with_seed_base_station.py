#!/usr/bin/env python3
"""`pbs sim --network config/network/lar-sim.json` read by a peer that reads reports the way the
seed team's base station does (robot.py getInfo: int() on the loop time, the message id and the
comms period, float() on the rest) and writes commands the way it does (sendInfo), including its
start command and the 7-element Defend of its corner branch: no report may raise, the simulator
must take every command (none undecodable) and every robot must report.

usage: test_sim_with_seed_base_station.py PBS LAR_SIM_PRESET
"""

import json
import os
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lar_test_util import Child, shifted_preset, temp_dir  # noqa: E402
from seed_peers import START_COMMAND, SeedBaseStation  # noqa: E402


def main(pbs, preset):
    config_path, offset, _ = shifted_preset(preset, temp_dir())
    bs = SeedBaseStation(range(1, 6), offset=offset)
    sim = Child([pbs, "sim", "--network", config_path, "--duration", "4", "--json"])
    start = time.monotonic()
    sent = 0
    while time.monotonic() - start < 4.5 and sim.proc.poll() is None:
        time.sleep(0.04)
        bs.receive()
        for n, r in bs.robots.items():
            if r["messages"] == 0:
                r["s2r"].sendto(START_COMMAND.encode(), r["to_robot"])
                continue
            if n == 3:  # strategy.py, their corner: [DEFEND, x, y, 0, 0, 0, 0]
                bs.send(n, [6, 1.25, -0.5, 0, 0, 0, 0])
            elif n == 4:
                bs.send(n, [5, -10.5, 0, 2.0, 1.5, 0.5, 0.5, 0])
            else:
                bs.send(n, [1, -2.0 + n, 1.0, 1, 0.0, 0.0, 0, 0])
            sent += 1
    code = sim.wait(30)
    failures = []
    if code != 0:
        failures.append("pbs sim exited %d: %s" % (code, sim.stderr))
    try:
        summary = json.loads(sim.lines[-1])
    except (IndexError, ValueError):
        summary = {}
        failures.append("no closing figures from pbs sim: %r" % sim.lines)
    for n, r in bs.robots.items():
        print("robot %d: %d reports, %d errors, commit %r, last %r" %
              (n, r["messages"], len(r["errors"]), r.get("commit"), r["last"]))
        if r["messages"] < 40:
            failures.append("robot %d: only %d reports" % (n, r["messages"]))
        for e in r["errors"][:3]:
            failures.append("robot %d: their base station would fail: %s" % (n, e))
    if summary.get("undecodable_received", 1) != 0:
        failures.append("pbs sim could not read %s commands" % summary.get("undecodable_received"))
    if summary.get("commands_received", 0) < sent // 2:
        failures.append("pbs sim took %s of %d commands" % (summary.get("commands_received"), sent))
    bs.close()
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
