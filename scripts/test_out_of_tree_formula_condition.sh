#!/usr/bin/env bash
# Installs PBS into a scratch prefix, builds the tutorial formula (race_pass) and the tutorial
# condition (ball_in_our_half) against the installed SDK as two separate CMake projects, and has
# the installed pbs (not rebuilt) list them with their parameters, score every pass of a
# situation with the formula (checked against the formula's own arithmetic), refuse a misspelt
# formula with the near miss, take the condition's branches by where the ball is, and play a
# match whose recorded decisions keep to the condition's hysteresis band.
# usage: test_out_of_tree_formula_condition.sh BUILD_DIR FORMULA_EXAMPLE_DIR CONDITION_EXAMPLE_DIR WORK_DIR
set -euo pipefail
condition_example=$3
source "$(dirname "$0")/out_of_tree_build.sh" "$1" "$2" "$4"
cmake -S "$condition_example" -B "$work/build-condition" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$work/configure-condition.log"
cmake --build "$work/build-condition" >"$work/build-condition.log"
pbs="$work/prefix/bin/pbs"
before=$(stat -c %Y "$pbs")
formulas="$work/build/plugins" conditions="$work/build-condition/plugins"

# Listed with what their code declares.
PBS_PLUGIN_PATH="$formulas:$conditions" "$pbs" plugins --json >"$work/plugins.json"
python3 - "$work/plugins.json" <<'PY'
import json, sys
plugins = {p["name"]: p for p in json.load(open(sys.argv[1]))}
race = plugins.get("race_pass") or sys.exit("race_pass not listed by the installed pbs")
half = plugins.get("ball_in_our_half") or sys.exit("ball_in_our_half not listed")
assert (race["kind"], half["kind"]) == ("formula", "condition"), (race["kind"], half["kind"])
names = lambda p: [d["name"] for d in p["parameters"]]
assert names(race) == ["ball_speed_m_s", "robot_speed_m_s", "reach_m", "sharpness_s", "range_m"], names(race)
assert names(half) == ["x_m", "margin_m"], names(half)
assert "pass_probability" in plugins, "the installed built-ins are not listed"
PY

# The player tree wrapped in the condition: every leaf's name starts with OurHalf or !OurHalf.
python3 - "$work/prefix/share/pbs/trees/player.json" "$work/player.json" <<'PY'
import json, sys
tree = json.load(open(sys.argv[1]))
tree.pop("$schema", None)
wrapped = {"condition": "ball_in_our_half", "params": {"margin_m": 1.0},
           "OurHalf": tree, "!OurHalf": json.loads(json.dumps(tree))}
json.dump(wrapped, open(sys.argv[2], "w"), indent=1)
PY
cat >"$work/strategy.json" <<JSON
{"plugin_paths": ["$formulas", "$conditions"], "trees": {"player": "player.json"},
 "formulas": {"pass": "race_pass", "goal": "goal_open_angle"},
 "plugins": {"race_pass": {"ball_speed_m_s": 6}}}
JSON
situation() {  # ball x, its owner
  cat <<JSON
{"team": [{"id": 1, "x": -10.4, "y": 0.0}, {"id": 2, "x": -3.0, "y": 1.0},
          {"id": 3, "x": 1.5, "y": 3.5}, {"id": 4, "x": 2.5, "y": -3.0}, {"id": 5, "x": 6.0, "y": 0.5}],
 "opponents": [{"x": 10.2, "y": -0.7}, {"x": 4.0, "y": 1.5}, {"x": 0.5, "y": -1.0}, {"x": -1.0, "y": 1.2}],
 "ball": {"x": $1, "y": 1.0, "owner": $2}}
JSON
}
situation -2.7 2 >"$work/our-half.json"
situation 3.0 4 >"$work/their-half.json"
"$pbs" eval "$work/our-half.json" --config "$work/strategy.json" >"$work/eval-ours.json"
"$pbs" eval "$work/their-half.json" --config "$work/strategy.json" >"$work/eval-theirs.json"
python3 - "$work/eval-ours.json" "$work/eval-theirs.json" <<'PY'
import json, math, sys
ours, theirs = (json.load(open(f)) for f in sys.argv[1:3])
# The condition: the first label of every field robot's player state.
for d, label in ((ours, "OurHalf"), (theirs, "!OurHalf")):
    states = [r["player_state"] for r in d["robots"] if r["player_state"]]
    assert states and all(s.split("/")[0] == label for s in states), (label, states)
# The formula: every pass edge is race_pass's arithmetic, with the config's ball speed.
def race(a, b, opponents, v_ball=6.0, v_robot=2.0, reach=0.3, sharp=0.25, rng=20.0):
    L = math.dist(a, b)
    p = math.exp(-L / rng)
    ux, uy = (b[0] - a[0]) / L, (b[1] - a[1]) / L
    for o in opponents:
        rx, ry = o[0] - a[0], o[1] - a[1]
        s = rx * ux + ry * uy
        if s <= 0 or s >= L:
            continue
        d = abs(rx * uy - ry * ux)
        p *= 1 / (1 + math.exp(-(max(0.0, d - reach) / v_robot - s / v_ball) / sharp))
    return p
w = ours["world"]
pos = {r["id"]: (r["x"], r["y"]) for r in w["team"]}
keeper = {r["id"] for r in w["team"] if r["goalkeeper"]}
opponents = [(o["x"], o["y"]) for o in w["opponents"]]
checked = 0
for e in ours["edges"]:
    if e["to"] == "goal" or e["to"] in keeper:
        continue
    want = race(pos[e["from"]], pos[e["to"]], opponents)
    assert abs(e["probability"] - want) < 1e-9, (e, want)
    checked += 1
assert checked >= 10, "too few pass edges checked: %d" % checked
print("race_pass scored %d passes as its arithmetic says" % checked)
PY

# A misspelt formula is refused with the near miss.
sed 's/"pass": "race_pass"/"pass": "race_pas"/' "$work/strategy.json" >"$work/typo.json"
if "$pbs" eval "$work/our-half.json" --config "$work/typo.json" 2>"$work/typo.log" >/dev/null; then
  echo "a misspelt formula was accepted"; exit 1
fi
grep -q "race_pas'.*did you mean 'race_pass'" "$work/typo.log" || { cat "$work/typo.log"; exit 1; }

# Played: a short match; outside the band x = +-1 m every field robot's first label follows the
# ball, inside it the last outcome holds, and both outcomes happen.
"$pbs" match --config "$work/strategy.json" --opponent ball-chaser --duration 40 --seed 5 --json \
  --log "$work/match.pbslog" >"$work/match.json"
"$pbs" replay "$work/match.pbslog" >"$work/decisions.jsonl"
python3 - "$work/decisions.jsonl" <<'PY'
import json, sys
seen, last = {"OurHalf": 0, "!OurHalf": 0}, {}
held = 0
for line in open(sys.argv[1]):
    d = json.loads(line)["decision"]
    ball = d["world"].get("ball", {})
    for r in d["robots"]:
        if not r.get("player_state"):
            continue
        label = r["player_state"].split("/")[0]
        seen[label] += 1
        if ball.get("known", True):
            x = ball["x"]
            if x < -1.0:
                assert label == "OurHalf", (d["time"], r["id"], x, label)
            elif x > 1.0:
                assert label == "!OurHalf", (d["time"], r["id"], x, label)
            elif r["id"] in last:
                held += 1
                assert label == last[r["id"]], ("flipped inside the band", d["time"], r["id"], x)
        last[r["id"]] = label
assert seen["OurHalf"] > 50 and seen["!OurHalf"] > 50, seen
print("ball_in_our_half in the match: %s, %d robot-ticks held inside the band" % (seen, held))
PY
[ "$(stat -c %Y "$pbs")" = "$before" ] || { echo "pbs was rebuilt"; exit 1; }
echo "out-of-tree race_pass and ball_in_our_half built against the installed SDK, listed, used, refused misspelt, and played"
