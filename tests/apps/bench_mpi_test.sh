#!/usr/bin/env bash
# mpirun -n 2 omniumi bench writes the summary a single process writes.
#   bench_mpi_test.sh MPIEXEC OMNIUMI_BINARY SUITE_FILE WORK_DIR
set -euo pipefail
mpiexec=$1 bin=$2 suite=$3 dir=$4/mpi.$$
rm -rf "$dir" && mkdir -p "$dir"
# Root in containers and CI; shared memory between the two local ranks only.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader
export OMPI_MCA_plm_rsh_agent=false OMPI_MCA_rmaps_base_oversubscribe=1
"$mpiexec" -n 2 "$bin" bench --suite "$suite" --threads 1 --out "$dir/mpi" >"$dir/mpi.out" 2>"$dir/mpi.err" ||
  { echo "FAIL: mpirun"; cat "$dir/mpi.out" "$dir/mpi.err"; exit 1; }
grep -q "x 2 ranks" "$dir/mpi.err" || { echo "FAIL: not 2 ranks"; cat "$dir/mpi.err"; exit 1; }
"$bin" bench --suite "$suite" --threads 2 --out "$dir/one" >/dev/null 2>&1
cmp "$dir/mpi/summary.json" "$dir/one/summary.json" || { echo "FAIL: summaries differ"; exit 1; }
[ "$(wc -l <"$dir/mpi/episodes.jsonl")" -eq "$(wc -l <"$dir/one/episodes.jsonl")" ]
echo "mpi: ok"
rm -rf "$dir"
