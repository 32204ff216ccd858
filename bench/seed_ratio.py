#!/usr/bin/python3
"""PBS's strategy tick against the seed's method (numpy/OpenCV), in one run, as a ratio.

  seed_ratio.py situations N TEAM SEED     prints N random situations as JSON Lines: TEAM robots
                                           a side, uniform positions on the field, the ball held
                                           by one of ours, by an opponent or by nobody (a third
                                           each), our goalkeeper on its line
  seed_ratio.py ratio --seed-reference PY --pbs BIN FILE.jsonl [--repeat N] [--rounds R]
                    [--cpu N|all]          times the seed's method (PY, seed_reference.py) and
                                           `pbs eval FILE --repeat N` on the same situations,
                                           alternately, R rounds, and prints the means and ratios;
                                           both on the same CPU: N, or each CPU of the machine in
                                           turn (all, the default)

The seed's method always computes a play from its holder, so a situation whose ball is the
opponent's or nobody's is given to it with our first field robot as the holder (its cost does not
depend on who holds the ball); PBS decides each situation as it is. For 5 v 5 the brief's own
figure is `seed_reference.py bench N` (its own random situations): `ratio` prints that too when
TEAM is 5. Times are per tick, in microseconds, wall clock on both sides (run on a quiet machine).

Both sides of a round run pinned to one CPU: the CPUs of a virtual machine need not be equally
fast (on the development machine one of the two ran PBS 1.55x and the seed's method 1.3x slower
than the other, for hours), and a ratio of two programs on two different CPUs measures the CPUs.
"""
import os
import importlib.util
import itertools
import json
import statistics
import subprocess
import sys
import time

import numpy as np

FIELD_L, FIELD_W = 22.0, 14.0


def situations(n, team, seed):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        def pt():
            return (round(float(rng.uniform(-FIELD_L / 2, FIELD_L / 2)), 3),
                    round(float(rng.uniform(-FIELD_W / 2, FIELD_W / 2)), 3))
        robots = [{"id": 1, "x": -FIELD_L / 2 + 0.5, "y": 0.0, "theta": 0.0}]
        for i in range(2, team + 1):
            x, y = pt()
            robots.append({"id": i, "x": x, "y": y, "theta": round(float(rng.uniform(-3, 3)), 3)})
        opponents = [dict(zip(("x", "y"), pt())) for _ in range(team)]
        kind = int(rng.integers(0, 3))
        if kind == 0:
            holder = robots[int(rng.integers(1, team))]
            ball = {"x": holder["x"], "y": holder["y"], "owner": holder["id"]}
        elif kind == 1:
            o = opponents[int(rng.integers(0, team))]
            ball = {"x": o["x"], "y": o["y"], "owner": "opponent"}
        else:
            x, y = pt()
            ball = {"x": x, "y": y, "owner": None}
        out.append({"team": robots, "opponents": opponents, "ball": ball})
    return out


def load_seed(path):
    spec = importlib.util.spec_from_file_location("seed_reference", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def for_seed(sit):
    s = json.loads(json.dumps(sit))
    if not isinstance(s["ball"].get("owner"), int):
        s["ball"]["owner"] = s["team"][1]["id"]
    return s


def time_seed(seed, sits):
    seed.tick(sits[0])
    t0 = time.perf_counter()
    for s in sits:
        seed.tick(s)
    return 1e6 * (time.perf_counter() - t0) / len(sits)


def time_pbs(pbs, path, repeat):
    out = subprocess.run([pbs, "eval", path, "--repeat", str(repeat)], check=True,
                         capture_output=True, text=True).stdout
    ticks = [json.loads(line)["timing_us"] for line in out.splitlines() if line.strip()]
    return (statistics.mean(t["mean_us"] for t in ticks), statistics.mean(t["maps"] for t in ticks))


def seed_bench(seed_path, n):
    out = subprocess.run([sys.executable, seed_path, "bench", str(n)], check=True,
                         capture_output=True, text=True).stdout
    return float(out.split(":")[1].split()[0])


def ratio(args):
    seed_path = pbs = None
    repeat, rounds, files, cpu = 200, 2, [], "all"
    it = iter(args)
    for a in it:
        if a == "--seed-reference":
            seed_path = next(it)
        elif a == "--pbs":
            pbs = next(it)
        elif a == "--repeat":
            repeat = int(next(it))
        elif a == "--rounds":
            rounds = int(next(it))
        elif a == "--cpu":
            cpu = next(it)
        else:
            files.append(a)
    if not seed_path or not pbs or len(files) != 1:
        sys.exit("usage: seed_ratio.py ratio --seed-reference PY --pbs BIN FILE.jsonl "
                 "[--repeat N] [--rounds R] [--cpu N|all]")
    allowed = sorted(os.sched_getaffinity(0))
    if cpu != "all" and (not cpu.isdigit() or int(cpu) not in allowed):
        sys.exit(f"--cpu: expected all or one of {', '.join(map(str, allowed))}, not '{cpu}'")
    cpus = allowed if cpu == "all" else [int(cpu)]
    with open(files[0]) as f:
        sits = [json.loads(line) for line in f if line.strip()]
    team = len(sits[0]["team"])
    seed = load_seed(seed_path)
    seed_sits = [for_seed(s) for s in sits]
    for r, c in itertools.product(range(rounds), cpus):
        os.sched_setaffinity(0, {c})  # this process (the seed's method) and its children (PBS)
        seed_us = time_seed(seed, seed_sits)
        pbs_us, maps_us = time_pbs(pbs, files[0], repeat)
        line = (f"round {r + 1}, cpu {c}: {team} v {team}, {len(sits)} situations: seed's method "
                f"{seed_us:.0f} us, PBS {pbs_us:.1f} us (maps {maps_us:.1f} us): "
                f"1/{seed_us / pbs_us:.0f}")
        if team == 5:
            bench_us = seed_bench(seed_path, len(sits))
            line += f"; seed_reference.py bench {len(sits)}: {bench_us:.0f} us, 1/{bench_us / pbs_us:.0f}"
        print(line, flush=True)


def main():
    if len(sys.argv) >= 5 and sys.argv[1] == "situations":
        for s in situations(int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])):
            print(json.dumps(s))
    elif len(sys.argv) >= 2 and sys.argv[1] == "ratio":
        ratio(sys.argv[2:])
    else:
        print(__doc__)


if __name__ == "__main__":
    main()
