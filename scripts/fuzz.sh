#!/usr/bin/env bash
# Builds the fuzz preset (clang, libFuzzer, ASan + UBSan) and runs each fuzz target for SECONDS
# (default 30), then prints a table: target, executions, executions per second, new crashes.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   (targets: anatomy session transfer_function volume
# label_layout; default all). Each target first replays tests/fuzz/regressions/<target>/, then
# fuzzes a corpus kept in build-fuzz/fuzz-runs/<target>/corpus (seeded from tests/fuzz/corpus/,
# growing from run to run); crash inputs land in build-fuzz/fuzz-runs/<target>/artifacts/.
# FUZZ_NO_BUILD=1 skips configure and build (for a second instance running other targets).
# FUZZ_RUNS=N stops each target after N executions instead (SECONDS is then an upper bound).
set -euo pipefail
seconds=${1:-30}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
    targets=(anatomy session transfer_function volume label_layout)
fi
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
if [ "${FUZZ_NO_BUILD:-0}" != 1 ]; then
    cmake --preset fuzz >/dev/null
    cmake --build --preset fuzz -j 2
fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$root/tests/ubsan.supp}

rows=()
status=0
for t in "${targets[@]}"; do
    bin=$root/build-fuzz/bin/ves_fuzz_$t
    [ -x "$bin" ] || { echo "no fuzz target $t ($bin)" >&2; exit 2; }
    dir=$root/build-fuzz/fuzz-runs/$t
    mkdir -p "$dir/corpus" "$dir/artifacts"
    cp -rn "$root/tests/fuzz/corpus/$t/." "$dir/corpus/"
    flags=(-rss_limit_mb=2048 -timeout=10 "-artifact_prefix=$dir/artifacts/")
    [ -f "$root/tests/fuzz/dict/$t.dict" ] && flags+=("-dict=$root/tests/fuzz/dict/$t.dict")
    [ "$t" = volume ] && flags+=(-malloc_limit_mb=256)
    before=$(find "$dir/artifacts" -type f | wc -l)
    regressions=$root/tests/fuzz/regressions/$t
    if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
        if ! "$bin" "${flags[@]}" "$regressions"/* >"$dir/regressions.log" 2>&1; then
            echo "$t: a regression input crashes again, see $dir/regressions.log" >&2
            status=1
        fi
    fi
    [ -n "${FUZZ_RUNS:-}" ] && flags+=("-runs=$FUZZ_RUNS")
    rc=0
    "$bin" "${flags[@]}" -max_total_time="$seconds" -print_final_stats=1 "$dir/corpus" >"$dir/fuzz.log" 2>&1 || rc=$?
    [ $rc -eq 0 ] || status=1
    execs=$(awk '/stat::number_of_executed_units:/ {n = $2} END {print n}' "$dir/fuzz.log")
    rate=$(awk '/stat::average_exec_per_sec:/ {n = $2} END {print n}' "$dir/fuzz.log")
    after=$(find "$dir/artifacts" -type f | wc -l)
    rows+=("$t ${execs:-?} ${rate:-?} $((after - before))")
done

printf '%-20s %14s %12s %12s\n' target executions execs/s new-crashes
for r in "${rows[@]}"; do
    # shellcheck disable=SC2086
    printf '%-20s %14s %12s %12s\n' $r
done
exit $status
