#!/bin/bash
# Runs every libFuzzer target of a fuzz build (cmake -DOFREQ_FUZZ=ON, see README.md) for SECONDS each on its
# checked-in seed corpus (corpus/<target>/, read only) plus a scratch corpus in BUILD/fuzz-corpus/<target>/,
# where new inputs and any crash-* artifact go. Exit status 1 when a target found a crash.
# Usage: tests/fuzz/run_fuzzers.sh BUILD [SECONDS] [TARGET...]
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="$(cd "${1:?usage: run_fuzzers.sh BUILD [SECONDS] [TARGET...]}" && pwd)"
seconds="${2:-20}"
shift 2 2>/dev/null
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=($(cd "$here/corpus" && ls))
export ASAN_OPTIONS=detect_leaks=0:${ASAN_OPTIONS:-} UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
failed=()
for t in "${targets[@]}"; do
    scratch="$build/fuzz-corpus/$t"
    mkdir -p "$scratch"
    echo "== $t: ${seconds} s"
    # An input may take 10 s; fuzzCapytaine's isolated child may spend its CPU limit (IsolationLimits: 20 s) inside
    # the netCDF library before it is stopped with an InputError, so that target gets 60 s (wall time: the CPU limit under a loaded machine).
    timeout=10
    [ "$t" = fuzzCapytaine ] && timeout=60
    if ! "$build/fuzz/$t" -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb=2048 -print_final_stats=1 \
            -artifact_prefix="$scratch/" "$scratch" "$here/corpus/$t" > "$scratch.log" 2>&1; then
        failed+=("$t")
        tail -40 "$scratch.log"
    else
        # The last two: fuzzCapytaine's isolated children print their own when the netCDF library dies in them.
        grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb)' "$scratch.log" | tail -2 | tr '\n' ' '
        echo "($(grep -c '^SUMMARY: ' "$scratch.log") sanitizer reports, in isolated children only)"
    fi
done
if [ ${#failed[@]} -gt 0 ]; then
    echo "libFuzzer found crashes in: ${failed[*]} (inputs in $build/fuzz-corpus/<target>/crash-*)" >&2
    exit 1
fi
