#!/usr/bin/env bash
# Fuzzes the parsers that take untrusted input (docs/safety.md "Fuzzing"): installs what is
# missing, configures and builds the `fuzz` preset (clang, libFuzzer, AddressSanitizer +
# UBSan), then runs each target for FUZZ_SECONDS seconds on a fresh copy of its seed corpus
# (fuzz/corpus/TARGET, copied to build/fuzz/corpus-work/TARGET, which keeps what the run
# found); the JSON targets also get the dictionary fuzz/json.dict. Stops at the first crash,
# sanitizer report, leak or hang, prints the input that caused it, and exits non-zero.
#
#   FUZZ_SECONDS   seconds per target (default 60)
#   FUZZ_TARGETS   space-separated subset of the targets (default: all four)
#   FUZZ_JOBS      build parallelism (default: nproc)
#   FUZZ_TIMEOUT   seconds one input may take before it counts as a hang (default 10)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

seconds="${FUZZ_SECONDS:-60}"
targets="${FUZZ_TARGETS:-scenario_fuzz calibration_fuzz link_message_fuzz session_event_fuzz}"
jobs="${FUZZ_JOBS:-$(nproc)}"
timeout="${FUZZ_TIMEOUT:-10}"
build=build/fuzz

scripts/install-deps.sh
cmake --preset fuzz >/dev/null
# shellcheck disable=SC2086
cmake --build "$build" -j "$jobs" --target $targets

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"

summary=()
for target in $targets; do
    binary="$build/fuzz/$target"
    seeds="fuzz/corpus/$target"
    work="$build/corpus-work/$target"
    artifacts="$build/artifacts/$target"
    log="$build/fuzz-$target.log"
    rm -rf "$work" "$artifacts"
    mkdir -p "$work" "$artifacts"
    cp "$seeds"/* "$work"/

    echo "fuzz: $target for ${seconds} s on $(find "$work" -type f | wc -l) seed(s) (log: $log)" >&2
    dict=()
    [[ $target == link_message_fuzz ]] || dict=(-dict=fuzz/json.dict)  # the JSON parsers
    status=0
    "$binary" -max_total_time="$seconds" -timeout="$timeout" -print_final_stats=1 "${dict[@]}" \
        -artifact_prefix="$artifacts/" "$work" >"$log" 2>&1 || status=$?

    runs="$(awk '/stat::number_of_executed_units:/ {print $2}' "$log" | tail -n 1)"
    found="$(find "$artifacts" -type f | head -n 1)"
    if [[ $status -ne 0 || -n "$found" ]]; then
        echo "fuzz: $target FAILED (exit $status) after ${runs:-?} executions" >&2
        # The report of the sanitizer, libFuzzer or the C++ runtime: from its first line on.
        first="$(grep -n -m 1 -E '^==[0-9]+==|runtime error:|^terminate called|ERROR: libFuzzer' \
            "$log" | cut -d: -f1 || true)"
        if [[ -n "$first" ]]; then
            tail -n "+$first" "$log" | head -n 60 >&2
        else
            tail -n 30 "$log" >&2
        fi
        if [[ -n "$found" ]]; then
            echo "fuzz: crashing input: $found" >&2
            echo "fuzz: reproduce with: $binary $found" >&2
        else
            echo "fuzz: no input was written; see $log" >&2
        fi
        if [[ ${#summary[@]} -gt 0 ]]; then
            printf '%s\n' "${summary[@]}"
        fi
        exit 1
    fi
    summary+=("$(printf '%-20s %12s executions, 0 crashes, corpus %s -> %s inputs' \
        "$target" "${runs:-?}" "$(find "$seeds" -type f | wc -l)" "$(find "$work" -type f | wc -l)")")
done

echo "fuzz: every target ran ${seconds} s without a finding" >&2
printf '%s\n' "${summary[@]}"
