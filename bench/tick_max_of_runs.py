#!/usr/bin/python3
"""The slowest tick of a match with preemption taken out.

A seeded match is the same tick by tick in every run (docs/simulator.md), so the least of one
tick's times over several runs is that tick's own cost; the most of those least times is the
slowest tick the strategy itself makes. A tick slow in one run only was preempted (another
process, the virtual machine).

  tick_max_of_runs.py LOG LOG [LOG ...]

Each LOG is `pbs match --seed S --log LOG --threads 1` of the same seed and options; the
decision records (team 0's) carry each tick's `timing_us.total` (docs/log-format.md).
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import record_situations  # noqa: E402  (the log reader)


def tick_times(path):
    times = []
    for kind, payload in record_situations.records(path):
        if kind == 4:  # decision records
            times.append(json.loads(payload)["timing_us"]["total"])
    return times


def main():
    paths = sys.argv[1:]
    if len(paths) < 2 or any(p.startswith("-") for p in paths):
        sys.exit(__doc__)
    runs = [tick_times(p) for p in paths]
    if len({len(r) for r in runs}) != 1:
        sys.exit("the logs have different numbers of ticks: not the same match")
    n = len(runs[0])
    if n < 2:
        sys.exit("fewer than two ticks in the logs")
    for path, r in zip(paths, runs):
        print(f"{path}: {n} ticks, mean {sum(r) / n:.1f} us, max {max(r):.0f} us")
    least = [min(r[i] for r in runs) for i in range(n)]
    i = max(range(1, n), key=lambda k: least[k])
    print(f"least of {len(runs)} runs per tick: mean {sum(least) / n:.1f} us, first tick "
          f"{least[0]:.0f} us, max after it {least[i]:.0f} us (tick {i})")


if __name__ == "__main__":
    main()
