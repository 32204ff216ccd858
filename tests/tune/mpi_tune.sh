#!/usr/bin/env bash
# pbs tune under a real mpirun on localhost: 3 ranks (rank 0 searches, 2 play) give the same
# search as --jobs 3 on the same seeds, and a worker killed in the middle loses only its match,
# which another worker plays again — the result is still the same.
# Usage: mpi_tune.sh PBS MPIRUN SCRATCH_DIR
set -euo pipefail
pbs=$1 mpirun=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir"
cat >"$dir/spec.json" <<'SPEC'
{"parameters": [
  {"plugin": "goal", "param": "threshold"},
  {"plugin": "pass", "param": "threshold"},
  {"state": "OurBall/InPath/MyBall/Goal", "map": "forward_field"},
  {"state": "!OurBall/NearBall/!Timeout", "map": "radius_with_ball"}
]}
SPEC
args=(tune --spec "$dir/spec.json" --duration 30 --population 5 --panel ball-chaser,incumbent
      --generations 2 --validate 0 --seed 5)
mpi=("$mpirun" --allow-run-as-root --oversubscribe)
fail() { echo "FAIL: $*" >&2; exit 1; }

"$pbs" "${args[@]}" --jobs 3 --out "$dir/jobs" 2>"$dir/jobs.log" || fail "--jobs 3: $(tail -3 "$dir/jobs.log")"
"${mpi[@]}" -np 3 "$pbs" "${args[@]}" --out "$dir/mpi" 2>"$dir/mpi.log" || fail "mpirun: $(tail -5 "$dir/mpi.log")"
grep -q "2 worker ranks" "$dir/mpi.log" || fail "rank 0 did not report 2 worker ranks"

same() {  # the generations' fitness, incumbents and validation of two reports
  python3 - "$1" "$2" <<'PY'
import json, sys
a, b = (json.load(open(p + "/report.json")) for p in sys.argv[1:3])
key = lambda r: ([(g["fitness"], g["incumbent"], g["incumbent_fitness"]) for g in r["generations"]], r["validation"])
if key(a) != key(b):
    sys.exit("reports differ:\n%s\n%s" % (key(a), key(b)))
if len(a["generations"]) != 2:
    sys.exit("expected 2 generations, got %d" % len(a["generations"]))
if all(f == -0.001 for g in a["generations"] for f in g["fitness"]):
    sys.exit("no goal in any match: the comparison would prove nothing")
PY
}
same "$dir/jobs" "$dir/mpi" || fail "mpirun -np 3 and --jobs 3 disagree"
cmp -s "$dir/jobs/tuned/player.json" "$dir/mpi/tuned/player.json" || fail "tuned trees differ"

# Kill one worker once the first generation is in: its match is played again elsewhere. (The
# timeout is well above a match's wall time even on a loaded machine, so only the kill trips it.)
"${mpi[@]}" --enable-recovery -np 3 "$pbs" "${args[@]}" --worker-timeout 20 --out "$dir/kill" \
  2>"$dir/kill.log" &
run=$!
for _ in $(seq 600); do
  [[ -f "$dir/kill/checkpoint.json" && -f "$dir/kill/candidates/rank-2/pid" ]] && break
  sleep 0.1
done
[[ -f "$dir/kill/checkpoint.json" ]] || { kill "$run"; fail "no checkpoint after 60 s"; }
victim=$(cat "$dir/kill/candidates/rank-2/pid")
kill -KILL "$victim"
status=0
wait "$run" || status=$?
kill -0 "$victim" 2>/dev/null && fail "rank 2 (pid $victim) survived SIGKILL"
grep -q "rank 2 did not answer in 20 s: its match (seed [0-9]*) is played again elsewhere" \
  "$dir/kill.log" || fail "no re-play reported: $(tail -5 "$dir/kill.log")"
[[ -f "$dir/kill/report.json" ]] || fail "no report after the kill (mpirun exit $status)"
same "$dir/jobs" "$dir/kill" || fail "the search with a killed worker differs"
echo "ok: mpirun -np 3 == --jobs 3, and with rank 2 killed (mpirun exit $status)"
