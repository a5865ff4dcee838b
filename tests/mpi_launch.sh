#!/usr/bin/env bash
# hywave under an MPI launcher (core/mpi_environment.hpp, app/main.cpp): `mpirun -np 1` runs the
# case as the serial run does, to the byte, and `mpirun -np 2` is refused with exit 2 and a
# message before anything runs.   usage: mpi_launch.sh HYWAVE MPIEXEC CASE
set -u
hywave=$1 mpiexec=$2 case=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# a container's root user, and a machine with fewer cores than ranks
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
set_end="--set time.end=0.2"
"$hywave" run "$case" --out "$dir/serial" $set_end --quiet --threads 1 || { echo "serial run failed"; exit 1; }
"$mpiexec" -np 1 "$hywave" run "$case" --out "$dir/one" $set_end --quiet --threads 1 ||
  { echo "mpirun -np 1 failed"; exit 1; }
for f in gauges.csv energy.csv; do
  cmp "$dir/serial/$f" "$dir/one/$f" || { echo "$f differs between the serial run and mpirun -np 1"; exit 1; }
done
grep -q '"ranks": 1' "$dir/one/summary.json" || { echo "summary.json has no mpi.ranks = 1"; exit 1; }
"$mpiexec" -np 2 "$hywave" run "$case" --out "$dir/two" $set_end --quiet > "$dir/two.log" 2>&1
rc=$?
[ "$rc" -ne 0 ] || { echo "mpirun -np 2 ran (exit 0): it must be refused"; exit 1; }
grep -q "2 MPI ranks: hywave runs a case on one rank," "$dir/two.log" ||
  { echo "mpirun -np 2: no message saying why"; cat "$dir/two.log"; exit 1; }
[ ! -e "$dir/two/gauges.csv" ] || { echo "mpirun -np 2 wrote outputs"; exit 1; }
echo "mpirun -np 1: the serial run's outputs; -np 2: refused (exit $rc)"
