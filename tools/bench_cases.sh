#!/bin/sh
# Simulated seconds per wall hour of the SPH's two schemes on whole runs, one after the
# other on this machine (make bench): the dam break to its end and the first
# CASE6_END seconds of regular case 6 coupled, THREADS threads each. Prints one line per
# run from its summary.json; outputs in OUT (default out/bench_cases).
set -eu
HYWAVE=${HYWAVE:-build/hywave}
THREADS=${THREADS:-2}
CASE6_END=${CASE6_END:-2.0}
OUT=${OUT:-out/bench_cases}
PY=/usr/bin/python3
mkdir -p "$OUT"
report() {
  $PY - "$1" "$2" <<'PYEOF'
import json, sys
d = json.load(open(sys.argv[1] + "/summary.json"))
s = d["sph"]
print("%-28s %-6s threads %d: %8.2f s simulated in %8.1f s wall = %7.1f s per wall hour "
      "(%d steps, %d sub-steps, %s)" % (sys.argv[2], s["scheme"], d["threads"], d["simulated_time"],
      d["wall_seconds"], 3600 * d["simulated_time"] / d["wall_seconds"], d["steps"], s["substeps"],
      d["status"]))
PYEOF
}
for scheme in dual paper; do
  "$HYWAVE" run cases/verification/sph_dam_break.yaml --out "$OUT/dam_break_$scheme" \
    --threads "$THREADS" --quiet --force --set sph.scheme=$scheme --set output.fields_every=0
  report "$OUT/dam_break_$scheme" "dam break (3200 particles)"
done
for scheme in dual paper; do
  "$HYWAVE" run cases/paper/regular_case6_coupled.yaml --out "$OUT/case6_$scheme" \
    --threads "$THREADS" --quiet --force --set sph.scheme=$scheme --set time.end=$CASE6_END \
    --set output.fields_every=0
  report "$OUT/case6_$scheme" "case 6 coupled, 0-$CASE6_END s"
done
