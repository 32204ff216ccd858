#!/usr/bin/env bash
# Installs PBS into a scratch prefix, builds the tutorial skill (Wave, wire id 8) against the
# installed SDK as a separate CMake project, and has the installed pbs (not rebuilt) list it with
# its declaration, hand it out from a game-tree copy (`pbs eval`), refuse a misspelt name with the
# near miss, and play it in a simulated match whose recorded decisions show its robots turning at
# its R argument.
# usage: test_out_of_tree_skill.sh BUILD_DIR EXAMPLE_DIR WORK_DIR
set -euo pipefail
source "$(dirname "$0")/out_of_tree_build.sh" "$@"
pbs="$work/prefix/bin/pbs"
before=$(stat -c %Y "$pbs")

# Listed with what its code declares.
PBS_PLUGIN_PATH="$work/build/plugins" "$pbs" plugins --json --kind skill >"$work/plugins.json"
python3 - "$work/plugins.json" <<'PY'
import json, sys
plugins = {p["name"]: p for p in json.load(open(sys.argv[1]))}
wave = plugins.get("wave") or sys.exit("wave not listed by the installed pbs")
skill = wave["skill"]
assert (skill["id"], skill["name"], skill["role"]) == (8, "Wave", "any_robot"), skill
assert [a["name"] for a in skill["arguments"]] == ["X", "Y", "R"], skill
assert plugins["kick"]["skill"]["id"] == 3, "the installed built-ins are not listed"
PY

# In use: a strategy config naming the plugin folder and a game-tree copy where Wave replaces
# every Move; its turn rate (its R argument) from the config.
python3 - "$work/prefix/share/pbs/trees/game.json" "$work/game.json" <<'PY'
import json, sys
def wave(node):
    if isinstance(node, dict):
        for k, v in node.items():
            if k == "skills":
                node[k] = ["Wave" if s == "Move" else s for s in v]
            else:
                wave(v)
    elif isinstance(node, list):
        for v in node:
            wave(v)
tree = json.load(open(sys.argv[1]))
wave(tree)
json.dump(tree, open(sys.argv[2], "w"), indent=1)
PY
cat >"$work/strategy.json" <<JSON
{"plugin_paths": ["$work/build/plugins"], "trees": {"game": "game.json"},
 "formulas": {"pass": "pass_probability", "goal": "goal_open_angle"},
 "plugins": {"wave": {"turn_rate_rad_s": 1.5}}}
JSON
cat >"$work/situation.json" <<'JSON'
{"team": [{"id": 1, "x": -10.4, "y": 0.0}, {"id": 2, "x": -3.0, "y": 1.0},
          {"id": 3, "x": 1.5, "y": 3.5}, {"id": 4, "x": 2.5, "y": -3.0}, {"id": 5, "x": 6.0, "y": 0.5}],
 "opponents": [{"x": 10.2, "y": -0.7}, {"x": 4.0, "y": 1.5}, {"x": 0.5, "y": -1.0}],
 "ball": {"x": -2.7, "y": 1.0, "owner": 2}}
JSON
"$pbs" eval "$work/situation.json" --config "$work/strategy.json" >"$work/eval.json"
python3 - "$work/eval.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
waves = [r for r in d["robots"] if r["skill"] == "Wave"]
assert waves, "pbs eval handed Wave to nobody: %s" % [r["skill"] for r in d["robots"]]
for r in waves:
    assert r["skill_id"] == 8 and r["args"][:2] == r["target"] and r["args"][2] == 1.5, r
PY

# A misspelt name is refused with the near miss among the loaded skills.
sed 's/"Wave"/"Wvae"/' "$work/game.json" >"$work/typo.json"
sed 's/"game.json"/"typo.json"/' "$work/strategy.json" >"$work/typo-strategy.json"
if "$pbs" eval "$work/situation.json" --config "$work/typo-strategy.json" 2>"$work/typo.log"; then
  echo "a misspelt skill was accepted"; exit 1
fi
grep -q "no skill 'Wvae' (did you mean 'Wave'?); skills are Stop, Move, Attack, Kick, Receive, Cover, Defend, Control, Wave" "$work/typo.log" || { cat "$work/typo.log"; exit 1; }

# Played: a short match (native codec), its decisions read back from the log. A robot on Wave
# turns at R = 1.5 rad/s: between two ticks 1/25 s apart its heading moves by about 0.06 rad.
"$pbs" match --config "$work/strategy.json" --opponent static --duration 20 --seed 5 --json \
  --log "$work/match.pbslog" >"$work/match.json"
"$pbs" replay "$work/match.pbslog" >"$work/decisions.jsonl"
python3 - "$work/decisions.jsonl" <<'PY'
import json, math, sys
prev, on_wave, turning = {}, 0, 0
for line in open(sys.argv[1]):
    d = json.loads(line)["decision"]
    poses = {r["id"]: r["theta"] for r in d["world"]["team"]}
    for r in d["robots"]:
        rid = r["id"]
        if r["skill"] == "Wave" and prev.get(rid, (None, None))[0] == "Wave":
            on_wave += 1
            step = math.remainder(poses[rid] - prev[rid][1], 2 * math.pi)
            turning += 0.04 < step < 0.08
        prev[rid] = (r["skill"], poses[rid])
assert on_wave > 50, "too few ticks on Wave: %d" % on_wave
assert turning > on_wave / 2, "its robots did not turn at R: %d of %d ticks" % (turning, on_wave)
print("Wave in the match: %d robot-ticks, turning at R in %d" % (on_wave, turning))
PY
[ "$(stat -c %Y "$pbs")" = "$before" ] || { echo "pbs was rebuilt"; exit 1; }
echo "out-of-tree Wave built against the installed SDK, listed, handed out, refused misspelt, and played"
