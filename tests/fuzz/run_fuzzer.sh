#!/usr/bin/env bash
# run_fuzzer.sh BINARY OPTIONS_FILE SECONDS CORPUS SEEDS [libFuzzer args...]
#
# Runs a fuzz target for SECONDS in all, new inputs going to CORPUS (SEEDS is
# read only), with the options of OPTIONS_FILE (one a line, written by
# tests/fuzz/CMakeLists.txt). Used by the fuzz.* ctests and by tools/fuzz.
#
# A finding stops the run: exit 1, the input in the artifact folder. One kind
# of finding does not: a crash, hang or exhaustion of memory inside HDF5 1.10
# on arguments our code has checked (tests/fuzz/fuzz_run_file.cpp lists what
# the harness avoids and what remains). Each such input is re-run and told
# apart from our own findings (triage below), logged, and fuzzing goes on from
# the corpus it grew, for the time left.
#
# Bounds: every libFuzzer run under timeout(1) (its time left plus a minute);
# files up to 4 GB (ulimit -f); memory by libFuzzer's -rss_limit_mb and
# -malloc_limit_mb (AddressSanitizer cannot run under ulimit -v: it reserves
# some 16 TB of address space for its shadow memory).
set -u
binary=$1 options_file=$2 seconds=$3 corpus=$4 seeds=$5
shift 5
mapfile -t options < "$options_file"
log=$(mktemp "${TMPDIR:-/tmp}/granmovie-fuzz-log-XXXXXX")
trap 'rm -f "$log"' EXIT
ulimit -f 4194304

# triage REPORT: "hdf5" when the report is of HDF5's own defect, else "ours".
# HDF5's: the first frame outside the sanitizers' and libFuzzer's runtime (and
# libc's signal frames) is in libhdf5, and, unless HDF5 was reading (the
# reader hands HDF5 no memory to read from), the memory it went wrong on was
# not ours: allocated by libhdf5, or no allocation at all (a wild pointer).
# A write past a buffer of ours is ours: we passed HDF5 too small a buffer.
# Ours too: everything else, and always a leak (HDF5's own are suppressed),
# an uncaught exception, undefined behaviour, a harness invariant, or a bad
# access to a stack or global (only our code is instrumented for those).
triage() {
  awk '
    # A frame that tells where: in a shared library other than the C and C++
    # runtime, or in code with a source line (ours, and the headers compiled
    # into it); the sanitizers and libFuzzer have neither.
    function relevant(line) {
      if (line ~ /libc_start|sysdeps\//) return 0
      if (line ~ /\.so[.0-9]*\+0x/) return line !~ /\/(libc|libm|libstdc\+\+|libgcc_s|ld-linux[^\/]*)\.so/
      return line ~ /\.(cpp|hpp|cc|h|c):[0-9]+/
    }
    /ERROR: LeakSanitizer|deadly signal|fuzz finding|runtime error|stack-buffer|stack-use|global-buffer|dynamic-stack/ { ours = 1 }
    /^READ of size/ { reading = 1 }
    /allocated by thread/ { in_alloc = 1; next }
    /^ +#[0-9]+ / {
      if (!in_alloc && first == "" && relevant($0)) first = $0
      if (in_alloc && alloc == "" && relevant($0)) alloc = $0
      next
    }
    END {
      hdf5 = (first ~ /libhdf5/) && (reading || alloc == "" || alloc ~ /libhdf5/)
      print (ours || !hdf5) ? "ours" : "hdf5"
    }'
}

start=$(date +%s)
runs=0 executed=0 skipped=()
while :; do
  left=$((seconds - ($(date +%s) - start)))
  [ $left -ge 1 ] || break
  runs=$((runs + 1))
  timeout --kill-after=10 $((left + 60)) "$binary" "${options[@]}" -max_total_time=$left -print_final_stats=1 \
    "$@" "$corpus" "$seeds" > "$log" 2>&1
  status=$?
  n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  executed=$((executed + ${n:-0}))
  grep -E '^#[0-9]+[[:space:]]' "$log" | tail -1  # libFuzzer's last status line: inputs, cov, ft, corpus
  [ $status -eq 0 ] && break
  artifact=$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -1)
  if [ -z "$artifact" ] || [ ! -f "$artifact" ]; then
    cat "$log"; echo "run_fuzzer.sh: the fuzzer failed (exit $status) without an input to show" >&2; exit 1
  fi
  # The report of the run, and of the input run again alone (the verdict needs it to reproduce).
  again=$(timeout 120 "$binary" "${options[@]}" "$artifact" 2>&1)
  if [ "$(triage <<< "$again")" = hdf5 ] && [ "$(triage < "$log")" = hdf5 ]; then
    echo "run_fuzzer.sh: HDF5's own defect, fuzzing on: $artifact: $(grep -m1 -E 'ERROR|ALARM' <<< "$again")" >&2
    skipped+=("$artifact")
    continue
  fi
  cat "$log"
  echo "run_fuzzer.sh: a finding: $artifact" >&2
  exit 1
done
echo "run_fuzzer.sh: $(basename "$binary"): $executed inputs in $(($(date +%s) - start)) s, $runs run(s), ${#skipped[@]} input(s) stopping HDF5 itself${skipped:+ (${skipped[*]})}" >&2
exit 0
