#!/usr/bin/env bash
# granmovie export end to end: GSD read back by gsd.hoomd and extended XYZ by a
# parser of its own (check_export.py), every frame against the run file; frame
# selections; bad input (exit 2, one clear line); no partial file left behind.
set -u
bin="$1/granmovie"; src="$2"
work=$(mktemp -d "${TMPDIR:-/tmp}/granmovie-export-XXXXXX"); trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
check() { /usr/bin/python3 "$src/tests/cli/check_export.py" "$@" || fail "check_export.py $*"; }
# expect_error CODE TEXT COMMAND...: the command exits CODE and says TEXT on stderr.
expect_error() {
  local code=$1 text=$2; shift 2
  local msg; msg=$("$@" 2>&1 >/dev/null); local got=$?
  [ $got -eq "$code" ] || fail "$* exited $got, expected $code ($msg)"
  echo "$msg" | grep -qF -- "$text" || fail "$*: message '$msg' lacks '$text'"
  echo "$msg" | grep -q "^granmovie export: " || fail "$*: message '$msg' lacks the prefix"
}

"$bin" run "$src/assets/scenes/tests/small_mixture.toml" -o "$work/run" --quiet || fail "run"
run="$work/run/run.h5"

"$bin" export "$run" -o "$work/all.gsd" || fail "export gsd"
check "$run" "$work/all.gsd"
"$bin" export "$run" -o "$work/all.xyz" || fail "export xyz"
check "$run" "$work/all.xyz"
"$bin" export "$run" -o "$work/some.gsd" --frames 2:9 --every 3 || fail "export --frames --every"
check "$run" "$work/some.gsd" --frames 2 9 --every 3
"$bin" export "$run" -o "$work/some.xyz" --frames 2:9 --every 3 || fail "export xyz --frames --every"
check "$run" "$work/some.xyz" --frames 2 9 --every 3
"$bin" export "$run" -o "$work/tail.xyz" --frames 7: || fail "--frames 7:"
check "$run" "$work/tail.xyz" --frames 7 1000
# Negative indices count from the end, as in a Python slice (11 frames).
"$bin" export "$run" -o "$work/neg.xyz" --frames -4:-1 || fail "--frames -4:-1"
check "$run" "$work/neg.xyz" --frames 7 10
"$bin" export "$run" -o "$work/last.xyz" --frames=-1 || fail "--frames=-1"
check "$run" "$work/last.xyz" --frames 10 11
"$bin" export "$run" -o "$work/one.GSD" --frames 4 || fail "--frames 4 (.GSD)"
cp "$work/one.GSD" "$work/one.gsd" && check "$run" "$work/one.gsd" --frames 4 5
"$bin" export "$run" -o "$work/named.dat" --format xyz || fail "--format xyz"
cp "$work/named.dat" "$work/named.xyz" && check "$run" "$work/named.xyz"
ln -s "$work/target.gsd" "$work/link.gsd"
"$bin" export "$run" -o "$work/link.gsd" || fail "export through a symbolic link"
[ -L "$work/link.gsd" ] && [ -f "$work/target.gsd" ] || fail "the link was replaced or its target not written"
lines=$("$bin" export "$run" -o - --frames 0:2 | wc -l)
[ "$lines" -eq $((2 * (2 + 330))) ] || fail "XYZ into a pipe: $lines lines"
ls "$work" | grep -q partial && fail "a .partial file was left: $(ls "$work")"

# Rough disks: orientation, moment_inertia and angmom as HOOMD-blue reads them.
"$bin" run "$src/assets/scenes/tests/small_mixture.toml" -o "$work/rough" --quiet \
  --set collisions.tangential_restitution=0.5 || fail "run rough"
"$bin" export "$work/rough/run.h5" -o "$work/rough.gsd" || fail "export rough gsd"
/usr/bin/python3 "$src/tests/cli/check_rough_export.py" "$work/rough/run.h5" "$work/rough.gsd" || fail "rough gsd"
check "$work/rough/run.h5" "$work/rough.gsd"

# Bad input: exit 2, one line naming the problem.
printf 'title = "x"\n[box]\nwidth = 0.02\nheight = 0.02\n[[species]]\nradius = 2.5e-4\ncount = 10\n[run]\nduration = 0.01\n' > "$work/nf.toml"
"$bin" run "$work/nf.toml" -o "$work/nf" --quiet || fail "run without frames"
expect_error 2 "the run has no frames" "$bin" export "$work/nf/run.h5" -o "$work/x.gsd"
expect_error 2 'unknown format ".txt"' "$bin" export "$run" -o "$work/x.txt"
expect_error 2 "unknown format (no extension)" "$bin" export "$run" -o "$work/x"
expect_error 2 "selects no frame" "$bin" export "$run" -o "$work/x.gsd" --frames 50:
expect_error 2 "selects no frame" "$bin" export "$run" -o "$work/x.gsd" --frames 5:3
expect_error 2 "selects no frame" "$bin" export "$run" -o "$work/x.gsd" --frames=-1:-3
expect_error 2 "the run has frames 0 to 10 (-11 to -1 from the end)" "$bin" export "$run" -o "$work/x.gsd" --frames=-12
expect_error 2 "expected a Python slice K:L" "$bin" export "$run" -o "$work/x.gsd" --frames a:b
expect_error 2 "--every: expected a whole number ≥ 1" "$bin" export "$run" -o "$work/x.gsd" --every 0
expect_error 2 "--format" "$bin" export "$run" -o "$work/x.gsd" --format pdb
expect_error 2 "must be a regular file" "$bin" export "$run" -o - --format gsd
expect_error 2 "not a regular file (a character device)" "$bin" export "$run" -o /dev/null --format xyz
expect_error 2 "does not exist" "$bin" export "$work/none.h5" -o "$work/x.gsd"
expect_error 2 "got a folder" "$bin" export "$run" -o "$work/run/"
echo "not a run" > "$work/bad.h5"
expect_error 2 "bad.h5" "$bin" export "$work/bad.h5" -o "$work/x.gsd"
ls "$work" | grep -qE '^x|partial' && fail "bad input left files: $(ls "$work")"
echo "export CLI ok"
