#!/usr/bin/env bash
# Installs PBS into a scratch prefix, builds the tutorial base map against the installed SDK as a
# separate CMake project, and checks that the installed pbs (not rebuilt) loads it.
# usage: test_out_of_tree_plugin.sh BUILD_DIR EXAMPLE_DIR WORK_DIR
set -euo pipefail
source "$(dirname "$0")/out_of_tree_build.sh" "$@"
# The share folder holds data only: no build file of the source tree's data folders.
[ -f "$work/prefix/share/pbs/trees/game.json" ] || { echo "trees not installed"; exit 1; }
if [ -e "$work/prefix/share/pbs/trees/CMakeLists.txt" ]; then
  echo "the install put trees/CMakeLists.txt into share/pbs/trees"; exit 1
fi
before=$(stat -c %Y "$work/prefix/bin/pbs")
PBS_PLUGIN_PATH="$work/build/plugins" "$work/prefix/bin/pbs" plugins --json >"$work/plugins.json"
grep -q '"name": "ring_map"' "$work/plugins.json" || { echo "ring_map not listed by the installed pbs"; exit 1; }
grep -q '"value": 2.5' "$work/plugins.json" || { echo "manifest override radius_m=2.5 not applied"; exit 1; }
grep -q '"name": "forward_field"' "$work/plugins.json" || { echo "installed built-ins not found"; exit 1; }

# The map in use: a strategy config that names the plugin folder and a player tree giving
# ring_map a weight in every player state. Robot 2 stands on the centre cell (col 120, row 80);
# the ring's warmest cells are radius_m = 2.5 m away, e.g. (2.55, 0.05): CSV line 81, value 146.
cat >"$work/situation.json" <<'JSON'
{"team": [{"id": 1, "x": -10.4, "y": 0.0}, {"id": 2, "x": 0.05, "y": 0.05}],
 "opponents": [], "ball": {"x": 5.0, "y": 3.0, "owner": null}}
JSON
player_tree() {  # map name, weight -> a player tree with that one weight in both states
  cat >"$work/player.json" <<JSON
{"condition": "our_ball",
 "OurBall": {"skill": "Move", "weights": {"$1": $2, "outside_field": 1}},
 "!OurBall": {"skill": "Move", "weights": {"$1": $2, "outside_field": 1}}}
JSON
}
cat >"$work/strategy.json" <<JSON
{"plugin_paths": ["$work/build/plugins"], "trees": {"player": "player.json"}}
JSON
ring_value() {  # weight -> value of robot 2's final map at (2.55, 0.05)
  player_tree ring_map "$1"
  rm -rf "$work/maps"
  "$work/prefix/bin/pbs" eval "$work/situation.json" --config "$work/strategy.json" \
    --maps "$work/maps" >"$work/eval.json"
  sed -n 81p "$work/maps/robot-2.csv" | cut -d, -f146
}
with=$(ring_value 1)
without=$(ring_value 0)
[ "$with" = "1" ] || { echo "ring_map with weight 1: expected 1 at its ring, got '$with'"; exit 1; }
[ "$without" = "0" ] || { echo "ring_map with weight 0: expected 0, got '$without'"; exit 1; }
# A typo in the tree's weights is refused, with the near miss.
player_tree ring_mpa 1
if "$work/prefix/bin/pbs" eval "$work/situation.json" --config "$work/strategy.json" 2>"$work/typo.log"; then
  echo "a weights typo was accepted"; exit 1
fi
grep -q "no base map 'ring_mpa' (did you mean 'ring_map'?)" "$work/typo.log" || { cat "$work/typo.log"; exit 1; }
[ "$(stat -c %Y "$work/prefix/bin/pbs")" = "$before" ] || { echo "pbs was rebuilt"; exit 1; }
echo "out-of-tree ring_map built against the installed SDK, loaded by the installed pbs, and shown in its heat map"
