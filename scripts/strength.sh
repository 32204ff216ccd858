#!/usr/bin/env bash
# The strength series of docs/strategy-strength.md: the shipped config (or --config FILE) against
# every yardstick opponent, N matches of D simulated seconds each on seeds SEED, SEED+1, ...,
# then one table per opponent: wins, draws, losses, goals, shots, passes, interceptions, own goals.
#
#   scripts/strength.sh                      # 20 matches of 1200 s on seeds 5000-5019 (the report)
#   scripts/strength.sh --seed 1000 --matches 10 --opponents "zone press"   # a tuning run
#
# Seeds: tune and experiment on 1000-1999 only; report on 5000-5019, which nobody looks at while
# tuning. Each series runs as two processes (the first half of the seeds and the second) under
# `nice -n 5`, never more: the machine is shared. The JSON of every series is kept in OUT (default
# build/strength/) so the table can be made again without replaying: --table-only.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PBS_BUILD_DIR:-$here/build}"
pbs="$build/bin/pbs"
seed=5000
matches=20
duration=1200
opponents="ball-chaser static zone press"
config=""
out="$build/strength"
table_only=0

while [[ $# -gt 0 ]]; do
  case "$1" in
    --seed) seed="$2"; shift 2 ;;
    --matches) matches="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --opponents) opponents="$2"; shift 2 ;;
    --config) config="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --table-only) table_only=1; shift ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "strength.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

[[ -x "$pbs" ]] || { echo "strength.sh: no $pbs; build first (cmake --build build)" >&2; exit 2; }
mkdir -p "$out"
config_args=()
[[ -n "$config" ]] && config_args=(--config "$config")

# Two processes, one a core: each plays its matches on one thread (--threads 1), also when the
# opponent is a PBS config.
first=$(( (matches + 1) / 2 ))
second=$(( matches - first ))
for opp in $opponents; do
  name="$out/${opp}-s${seed}-n${matches}-d${duration}"
  if [[ $table_only == 0 ]]; then
    nice -n 5 "$pbs" match "${config_args[@]}" --opponent "$opp" --seed "$seed" \
      --matches "$first" --duration "$duration" --threads 1 --json > "$name.a.json" &
    a=$!
    if (( second > 0 )); then
      nice -n 5 "$pbs" match "${config_args[@]}" --opponent "$opp" --seed $(( seed + first )) \
        --matches "$second" --duration "$duration" --threads 1 --json > "$name.b.json" &
      b=$!
      wait "$b"
    else
      echo '{"matches": []}' > "$name.b.json"
    fi
    wait "$a"
  fi
done

python3 - "$out" "$seed" "$matches" "$duration" $opponents <<'EOF'
import json, sys
out, seed, matches, duration = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
print(f"seeds {seed}-{seed + matches - 1}, {matches} matches of {duration} s each\n")
print("| opponent | W | D | L | goals | shots | passes (completed) | interceptions | own goals | PBS possession |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for opp in sys.argv[5:]:
    games = []
    for part in "ab":
        with open(f"{out}/{opp}-s{seed}-n{matches}-d{duration}.{part}.json") as f:
            j = json.load(f)
        games += j["matches"] if "matches" in j else [j]
    w = sum(g["score"][0] > g["score"][1] for g in games)
    d = sum(g["score"][0] == g["score"][1] for g in games)
    l = len(games) - w - d
    def tot(team, key):
        return sum(g["teams"][team].get(key, 0) for g in games)
    poss = sum(g["teams"][0]["possession_s"] for g in games)
    both = poss + sum(g["teams"][1]["possession_s"] for g in games)
    print(f"| {opp} | {w} | {d} | {l} | {tot(0, 'goals')}-{tot(1, 'goals')} | "
          f"{tot(0, 'shots')}-{tot(1, 'shots')} | "
          f"{tot(0, 'passes_tried')} ({tot(0, 'passes_completed')})-"
          f"{tot(1, 'passes_tried')} ({tot(1, 'passes_completed')}) | "
          f"{tot(0, 'interceptions')}-{tot(1, 'interceptions')} | "
          f"{tot(0, 'own_goals')}-{tot(1, 'own_goals')} | "
          f"{100 * poss / both if both else 50:.0f} % |")
EOF
