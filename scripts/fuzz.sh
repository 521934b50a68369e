#!/usr/bin/env bash
# Builds the libFuzzer targets with Debian's clang (build/fuzz) and runs each for a while on a
# copy of its corpus (cpp/fuzz/corpus/<target>/; new inputs go to build/fuzz/corpus-work).
#   bash scripts/fuzz.sh            # 60 s per target
#   bash scripts/fuzz.sh 600        # 600 s per target
# Every directory under cpp/fuzz/corpus names a target. Exits non-zero when any target ends on a
# crash, leak, timeout or sanitizer report (libFuzzer writes the input to build/fuzz/crash-*).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH="${1:-60}"
VENV="${PIVOTPLAN_VENV:-.venv}"
PY="$(realpath -sm "$VENV/bin/python")"  # -s: keep the venv's symlink (its site-packages)
cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DPIVOTPLAN_BUILD_FUZZ=ON \
  -DPIVOTPLAN_BUILD_TESTS=OFF -DPIVOTPLAN_BUILD_BENCH=OFF -DPython_EXECUTABLE="$PY" >/dev/null
targets=()
for d in cpp/fuzz/corpus/*/; do targets+=("$(basename "$d")"); done
cmake --build build/fuzz --target "${targets[@]}"
# The targets run side by side, one per core (nproc), each for SECONDS_EACH of wall time; each
# one's output is printed when it ends, and every exit status is checked.
jobs_max="$(nproc)"
logdir=build/fuzz/logs
mkdir -p "$logdir"
run_target() {
  local t="$1"
  mkdir -p "build/fuzz/corpus-work/$t"
  (cd build/fuzz && "./cpp/$t" -max_total_time="$SECONDS_EACH" -max_len=65536 -timeout=10 \
     -print_final_stats=1 "corpus-work/$t" "../../cpp/fuzz/corpus/$t") >"$logdir/$t.log" 2>&1
}
pids=()
names=()
failed=0
wait_one() {  # waits for the oldest running target, prints its log tail, records a failure
  local pid="${pids[0]}" t="${names[0]}"
  pids=("${pids[@]:1}")
  names=("${names[@]:1}")
  local rc=0
  wait "$pid" || rc=$?
  echo "pivotplan: fuzzed $t for ${SECONDS_EACH} s (exit status $rc)"
  tail -n 12 "$logdir/$t.log"
  if [ "$rc" -ne 0 ]; then failed=1; fi
}
for t in "${targets[@]}"; do
  if [ "${#pids[@]}" -ge "$jobs_max" ]; then wait_one; fi
  run_target "$t" &
  pids+=("$!")
  names+=("$t")
done
while [ "${#pids[@]}" -gt 0 ]; do wait_one; done
if [ "$failed" -ne 0 ]; then
  echo "pivotplan: a fuzz target failed; its input is in build/fuzz/crash-* (log: $logdir)" >&2
  exit 1
fi
