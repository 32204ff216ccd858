#!/bin/bash
# Checks that two builds of `pbs` decide the same and draw the same heat maps, byte for byte:
# `pbs eval` on every situation of bench/situations/ (the decision JSON without its timings) and
# `pbs eval --maps DIR --maps-detail` on each situation alone (every CSV, JSON and PNG).
#
#   bench/compare_outputs.sh OLD_BIN_DIR NEW_BIN_DIR [SITUATIONS.jsonl ...]
#
# A speed change must print "same" here; anything else names the first file that differs.
set -euo pipefail
old=$1 new=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
files=("$@")
[ ${#files[@]} -gt 0 ] || files=("$here"/situations/*.jsonl "$here"/../config/situations/demo.json)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

strip_timing() {
  /usr/bin/python3 -c '
import json, sys
for line in sys.stdin:
    d = json.loads(line)
    d.pop("timing_us", None)
    print(json.dumps(d, sort_keys=True))'
}

status=0
for f in "${files[@]}"; do
  name=$(basename "$f")
  "$old/pbs" eval "$f" | strip_timing > "$work/$name.old"
  "$new/pbs" eval "$f" | strip_timing > "$work/$name.new"
  if ! cmp -s "$work/$name.old" "$work/$name.new"; then
    echo "decisions differ: $f"
    status=1
  fi
  i=0
  while IFS= read -r line; do
    [ -n "$line" ] || continue
    i=$((i + 1))
    for side in old new; do
      dir="$work/maps-$side/$name-$i"
      mkdir -p "$dir"
      bin=$old
      [ $side = new ] && bin=$new
      printf '%s\n' "$line" | "$bin/pbs" eval - --maps "$dir" --maps-detail > /dev/null
    done
    if ! diff -rq "$work/maps-old/$name-$i" "$work/maps-new/$name-$i" > /dev/null; then
      echo "maps differ: $f line $i"
      diff -rq "$work/maps-old/$name-$i" "$work/maps-new/$name-$i" | head -3
      status=1
    fi
  done < <(if [[ $f == *.jsonl ]]; then cat "$f"; else /usr/bin/python3 -c 'import json,sys; print(json.dumps(json.load(open(sys.argv[1]))))' "$f"; fi)
  echo "$name: $i situations compared"
done
[ $status = 0 ] && echo "same"
exit $status
