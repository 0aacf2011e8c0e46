#!/usr/bin/env bash
# granmovie analyze end to end: every dataset against the run file and the
# measures against tools/paper/claims.py (check_analysis.py); --csv tables;
# --frames; one measurement alone; bad input (a damaged run file, --frames
# out of range, an output over the input): exit 2, one clear line, nothing
# left behind.
set -u
bin="$1/granmovie"; src="$2"
work=$(mktemp -d "${TMPDIR:-/tmp}/granmovie-analyze-XXXXXX"); trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
check() { /usr/bin/python3 "$src/tests/cli/check_analysis.py" "$@" || fail "check_analysis.py $*"; }
# expect_error CODE TEXT COMMAND...: the command exits CODE and says TEXT on stderr.
expect_error() {
  local code=$1 text=$2; shift 2
  local msg; msg=$("$@" 2>&1 >/dev/null); local got=$?
  [ $got -eq "$code" ] || fail "$* exited $got, expected $code ($msg)"
  echo "$msg" | grep -qF -- "$text" || fail "$*: message '$msg' lacks '$text'"
  echo "$msg" | grep -q "^granmovie analyze: " || fail "$*: message '$msg' lacks the prefix"
}

"$bin" run "$src/assets/scenes/tests/small_mixture.toml" -o "$work/run" --quiet || fail "run"
run="$work/run/run.h5"

"$bin" analyze "$run" -o "$work/all.h5" --csv "$work/tables" || fail "analyze"
check "$run" "$work/all.h5" "$src"
for t in rdf clusters msd velocities measures; do
  [ -s "$work/tables/$t.csv" ] || fail "--csv: no $t.csv"
done
head -1 "$work/tables/rdf.csv" | grep -qx "species_a,species_b,r_m,g,pairs" || fail "rdf.csv header"
ls "$work"/*.partial* "$work/tables"/*.partial* 2>/dev/null && fail "partial files left"

"$bin" analyze "$run" -o "$work/some.h5" --frames 2:9 || fail "--frames 2:9"
check "$run" "$work/some.h5" "$src" --frames 2 9

# One measurement alone: only its group.
"$bin" analyze "$run" -o "$work/rdf.h5" --rdf || fail "--rdf"
/usr/bin/python3 -c "
import h5py, sys
f = h5py.File(sys.argv[1], 'r')
assert 'rdf' in f and not any(g in f for g in ('clusters', 'msd', 'velocities', 'measures')), list(f)
" "$work/rdf.h5" || fail "--rdf wrote other groups"

expect_error 2 "selects no frame" "$bin" analyze "$run" -o "$work/x.h5" --frames 50:60
expect_error 2 "the run has frames 0 to 10" "$bin" analyze "$run" -o "$work/x.h5" --frames 11
expect_error 2 "expected a Python slice" "$bin" analyze "$run" -o "$work/x.h5" --frames a:b
expect_error 2 "-o" "$bin" analyze "$run" -o "$run"
head -c 20000 "$run" > "$work/damaged.h5"
expect_error 2 "damaged.h5" "$bin" analyze "$work/damaged.h5" -o "$work/x.h5"
[ -e "$work/x.h5" ] && fail "a failed analysis left x.h5"
ls "$work"/x.partial* 2>/dev/null && fail "a failed analysis left its partial file"
echo "analyze_cli: ok"
