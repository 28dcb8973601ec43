#!/bin/sh
# Test mpi_sweep_two_ranks (doc/parallel.md): the sweep of validation/mpi_sweep/sweep.deck
# serially and on 2 MPI ranks, twice; the two 2-rank runs must give the same bytes (the
# same K, the same numbers) and the same files as the serial run, whose numbers they must
# match within validation/mpi_sweep/tolerance.txt.
# usage: check_mpi_sweep.sh IMRA MPIEXEC CASE_DIR WORK_DIR
set -eu
imra=$1 mpiexec=$2 case=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
# mpirun as root (containers, CI) needs these; --oversubscribe: 2 ranks on fewer cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 IMRA_THREADS=1
"$imra" run "$case/sweep.deck" -o "$work/serial" -q
for k in a b; do
  "$mpiexec" --oversubscribe -np 2 "$imra" run "$case/sweep.deck" -o "$work/mpi_$k" -q
done
for f in $(cd "$work/serial" && ls); do
  [ -d "$work/serial/$f" ] && continue  # <case>.set: the link to the run folder (its files are the names compared)
  cmp "$work/mpi_a/$f" "$work/mpi_b/$f" || { echo "2-rank runs differ in $f"; exit 1; }
done
[ "$(cd "$work/serial" && ls)" = "$(cd "$work/mpi_a" && ls)" ] || { echo "the 2-rank run wrote other files"; exit 1; }
rtol=$(awk '$1 == "rtol" {print $2}' "$case/tolerance.txt")
atol=$(awk '$1 == "atol" {print $2}' "$case/tolerance.txt")
python3 "$(dirname "$0")/compare_results.py" "$work/serial/sweep.json" "$work/mpi_a/sweep.json" --rtol "$rtol" --atol "$atol"
