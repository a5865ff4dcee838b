#!/usr/bin/env bash
# hywave under an MPI launcher (core/mpi_environment.hpp, app/main.cpp, sph/decomposition.hpp).
#   - mpirun -np 1 runs a case as the serial run does, to the byte;
#   - mpirun -np 2 and -np 3 split the dam break into strips (with the load balancing every
#     5 steps) and give the serial run's gauges, probes and energies (particle count, mass,
#     each energy) to the byte;
#   - a -np 2 run stopped at 0.5 s and resumed from its per-rank checkpoints gives the
#     uninterrupted run's gauges to the byte; the fields are one .vtu per rank and a .pvtu;
#   - the coupled flume on two ranks gives the serial run's gauges and energies to the byte
#     (also with the riemann viscosity and MLS ghosts),
#     and on three (a cut through its coupling region, feedback eta_w) its gauges;
#   - mpirun -np 2 on a case without SPH (FNPF only) is refused with exit 2 and the
#     reason, before anything is written.
# usage: mpi_launch.sh HYWAVE MPIEXEC DAM_BREAK_CASE COUPLED_CASE REFUSED_CASE
set -u
hywave=$1 mpiexec=$2 case=$3 coupled=$4 refused=$5
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# a container's root user, and a machine with fewer cores than ranks
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
fail() { echo "FAIL: $*"; exit 1; }
run() { "$@" --quiet --threads 1 --set time.end=1.0 --set sph.balance_every=5 || fail "$* failed"; }
run "$hywave" run "$case" --out "$dir/serial"
run "$mpiexec" -np 1 --bind-to none "$hywave" run "$case" --out "$dir/one"
for f in gauges.csv probes.csv energy.csv; do
  cmp -s "$dir/serial/$f" "$dir/one/$f" || fail "$f differs between the serial run and mpirun -np 1"
done
grep -q '"ranks": 1' "$dir/one/summary.json" || fail "summary.json has no mpi.ranks = 1"
for n in 2 3; do
  run "$mpiexec" -np $n --bind-to none "$hywave" run "$case" --out "$dir/np$n"
  for f in gauges.csv probes.csv; do
    cmp -s "$dir/serial/$f" "$dir/np$n/$f" || fail "$f differs between the serial run and mpirun -np $n"
  done
  grep -q "\"ranks\": $n" "$dir/np$n/summary.json" || fail "-np $n: summary.json has no mpi.ranks = $n"
  [ "$(wc -l < "$dir/np$n/decomposition.csv")" -gt 2 ] || fail "-np $n: no load balancing in decomposition.csv"
  # the energies and the mass are exact sums (core/exact_sum.hpp): the same bytes
  cmp -s "$dir/serial/energy.csv" "$dir/np$n/energy.csv" || fail "-np $n: energy.csv differs from the serial run"
  [ "$(wc -l < "$dir/np$n/energy.csv")" -gt 50 ] || fail "-np $n: energy.csv has too few rows"
done
echo "-np 2, 3: the serial run's gauges, probes and energies to the byte"
# stopped at 0.5 s and resumed on the same two ranks
"$mpiexec" -np 2 --bind-to none "$hywave" run "$case" --out "$dir/part" --quiet --threads 1 --set time.end=0.5 \
  --set sph.balance_every=5 || fail "-np 2 to 0.5 s failed"
[ -f "$dir/part/checkpoint/state.bin" ] && [ -f "$dir/part/checkpoint/state.rank1.bin" ] || fail "no per-rank checkpoints"
run "$mpiexec" -np 2 --bind-to none "$hywave" run "$case" --out "$dir/part" --resume
cmp -s "$dir/np2/gauges.csv" "$dir/part/gauges.csv" || fail "the resumed -np 2 run's gauges differ from the uninterrupted run's"
grep -q '<Piece Source="sph_000000_1.vtu"/>' "$dir/np2/fields/sph_000000.pvtu" || fail "no .pvtu of the ranks' pieces"
grep -q 'sph_000000.pvtu' "$dir/np2/fields/sph.pvd" || fail "sph.pvd does not list the .pvtu"
# the .pvtu lists the types its pieces hold (ParaView reads the pieces by them)
/usr/bin/python3 - "$dir/np2/fields" <<'PY' || fail "the .pvtu's types differ from its pieces'"
import re, sys
d = sys.argv[1]
whole = open(d + "/sph_000000.pvtu").read()
listed = dict((n, t) for t, n in re.findall(r'<PDataArray type="([^"]+)" Name="([^"]+)"', whole))
points = re.search(r'<PPoints>\s*<PDataArray type="([^"]+)"', whole).group(1)
for k in range(2):
    head = open("%s/sph_000000_%d.vtu" % (d, k), "rb").read().split(b"<AppendedData")[0].decode()
    held = dict((n, t) for t, n in re.findall(r'<DataArray type="([^"]+)" Name="([^"]+)"', head))
    assert all(held[n] == t for n, t in listed.items()), (listed, held)
    assert re.search(r'<Points>\s*<DataArray type="([^"]+)"', head).group(1) == points
PY
echo "-np 2 resumed: the uninterrupted run's gauges; fields: a .vtu per rank and a .pvtu"
# the coupled flume (FNPF -> open end -> SPH -> feedback) on two ranks
"$hywave" run "$coupled" --out "$dir/c1" --quiet --threads 1 --set time.end=3 || fail "coupled serial run failed"
"$mpiexec" -np 2 --bind-to none "$hywave" run "$coupled" --out "$dir/c2" --quiet --threads 1 --set time.end=3 ||
  fail "coupled -np 2 failed"
for f in gauges.csv energy.csv; do
  cmp -s "$dir/c1/$f" "$dir/c2/$f" || fail "coupled: $f differs between the serial run and mpirun -np 2"
done
echo "coupled -np 2: the serial run's gauges and energies to the byte"
# the same with the riemann viscosity and MLS ghosts (energies and masses are exact sums:
# core/exact_sum.hpp)
rm_set="--set sph.viscosity=riemann --set sph.ghost_interpolation=mls"
"$hywave" run "$coupled" --out "$dir/m1" --quiet --threads 1 --set time.end=3 $rm_set || fail "coupled riemann serial run failed"
"$mpiexec" -np 2 --bind-to none "$hywave" run "$coupled" --out "$dir/m2" --quiet --threads 1 --set time.end=3 $rm_set ||
  fail "coupled riemann -np 2 failed"
for f in gauges.csv energy.csv; do
  cmp -s "$dir/m1/$f" "$dir/m2/$f" || fail "coupled, riemann and MLS ghosts: $f differs between the serial run and mpirun -np 2"
done
echo "coupled, riemann and MLS ghosts, -np 2: the serial run's gauges and energies to the byte"
# three ranks put a cut through the coupling region, where the FNPF reads the SPH's surface
# velocity (feedback eta_w) from a strip's water and its neighbour's halo copies
fb="--set coupling.feedback=eta_w"
"$hywave" run "$coupled" --out "$dir/w1" --quiet --threads 1 --set time.end=3 $fb || fail "coupled eta_w serial run failed"
"$mpiexec" -np 3 --bind-to none "$hywave" run "$coupled" --out "$dir/w3" --quiet --threads 1 --set time.end=3 $fb ||
  fail "coupled eta_w -np 3 failed"
cmp -s "$dir/w1/gauges.csv" "$dir/w3/gauges.csv" || fail "coupled eta_w: gauges.csv differs between the serial run and -np 3"
echo "coupled, feedback eta_w, -np 3: the serial run's gauges to the byte"
"$mpiexec" -np 2 "$hywave" run "$refused" --out "$dir/two" --set time.end=0.2 --quiet > "$dir/two.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "mpirun -np 2 on an FNPF-only case: exit $rc, not 2"
grep -q "2 MPI ranks: the ranks divide the SPH" "$dir/two.log" || { cat "$dir/two.log"; fail "no message saying why"; }
[ ! -e "$dir/two/gauges.csv" ] || fail "the refused launch wrote outputs"
echo "mpirun -np 2 on an FNPF-only case: refused (exit $rc)"
# stopped under a launcher as `timeout -s USR1` stops it: SIGUSR1 to mpirun and then to its
# process group (the ranks get it twice: from mpirun, which passes it on, and from the
# group), once the run is under way; then SIGTERM to mpirun alone (timeout --foreground),
# which mpirun turns into SIGTERM to each rank. Each resumes to the uninterrupted run's bytes.
stop_and_resume() {  # SIGNAL GROUP(yes|no) OUT
  local sig=$1 group=$2 out=$3
  setsid "$mpiexec" -np 2 --bind-to none "$hywave" run "$case" --out "$out" --quiet --threads 1 --set time.end=1.0 \
    --set sph.balance_every=5 --set output.progress_every=0.02 > "$out.log" 2>&1 &  # (the CSVs flushed as often)
  local pid=$! k
  for k in $(seq 1 3000); do
    [ -f "$out/gauges.csv" ] && [ "$(wc -l < "$out/gauges.csv")" -ge 8 ] && break
    sleep 0.01
  done
  kill -"$sig" "$pid"
  [ "$group" = yes ] && kill -"$sig" -- "-$pid"
  wait "$pid"
  grep -q '"status": "stopped"' "$out/summary.json" || { cat "$out.log"; fail "SIG$sig under mpirun: not stopped"; }
  grep -q "go on with: mpirun -np 2 " "$out.log" || { cat "$out.log"; fail "SIG$sig: the hint has no mpirun -np 2"; }
  run "$mpiexec" -np 2 --bind-to none "$hywave" run "$case" --out "$out" --resume
  cmp -s "$dir/np2/gauges.csv" "$out/gauges.csv" || fail "SIG$sig under mpirun, resumed: gauges differ from the uninterrupted run"
}
stop_and_resume USR1 yes "$dir/usr1"
stop_and_resume TERM no "$dir/term"
echo "mpirun -np 2 stopped by SIGUSR1 (twice) and by SIGTERM, resumed: the uninterrupted run's gauges to the byte"
# more ranks than the domain has room for: refused, before anything runs
"$mpiexec" -np 16 --bind-to none "$hywave" run "$case" --out "$dir/many" --quiet --threads 1 --set time.end=0.01 \
  > "$dir/many.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] || { cat "$dir/many.log"; fail "mpirun -np 16 on the dam break: exit $rc, not 2"; }
grep -q "16 MPI ranks: cut into 16 strips" "$dir/many.log" || { cat "$dir/many.log"; fail "no message for -np 16"; }
echo "mpirun -np 16 on the dam break: refused (exit $rc)"
