#!/usr/bin/env bash
# granmovie regress end to end (docs/image-regression.md): each tolerance
# (threshold, pixel budget, antialias, SSIM, several goldens) passing at its
# edge and failing past it, missing goldens, --update rewriting only failing
# and missing cases, the JUnit file parsed, the report's files, bad suites
# (file:line:key, exit 2), run files absent or damaged, scene cases cached,
# -j 2 agreeing with -j 1; and compare's --json, --antialias, --min-ssim and
# several goldens.
set -u
bin="$1/granmovie"; src="$2"
work=$(mktemp -d "${TMPDIR:-/tmp}/granmovie-regress-XXXXXX")
[ "${GRANMOVIE_KEEP_TEMP:-0}" = 1 ] || trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
py=/usr/bin/python3
cd "$work" || exit 2

cp "$src/assets/scenes/tests/small_mixture.toml" scene.toml
"$bin" run scene.toml -o run --quiet || fail "run"
mkdir g
"$bin" render run/run.h5 -o g/last.png || fail "render"
"$bin" render run/run.h5 --frame 9 -o g/f9.png || fail "render"
"$bin" render run/run.h5 --frame 8 -o g/f8.png || fail "render"
"$bin" render run/run.h5 -o g/grey16.png --set 'species.small.color="#101010"' || fail "render"
"$bin" render run/run.h5 -o g/aliased.png --set render.antialias=false || fail "render"

# A number from compare --json: json_field FIELD compare-args...
json_field() {
  local field=$1; shift
  "$bin" compare "$@" --json | $py -c "import json,sys; d=json.load(sys.stdin); c=d['goldens'][0]['comparison']; print(c['$field'])"
}
bad9=$(json_field bad_pixels g/f9.png g/last.png)
[ "$bad9" -gt 100 ] || fail "frames 9 and 10 differ in only $bad9 pixels"
aa_left=$(json_field bad_pixels g/aliased.png g/last.png --antialias --threshold 16)
aa_all=$(json_field bad_pixels g/aliased.png g/last.png --threshold 16)
aa_forgiven=$(json_field antialiased_pixels g/aliased.png g/last.png --antialias --threshold 16)
[ $((aa_left + aa_forgiven)) -eq "$aa_all" ] || fail "antialias: $aa_left counted + $aa_forgiven forgiven != $aa_all"
[ "$aa_left" -lt $((aa_all / 100)) ] || fail "antialias forgave too little: $aa_left of $aa_all left"
ssim9=$(json_field ssim g/f9.png g/last.png --min-ssim -1)
$py -c "import sys; s=float('$ssim9'); sys.exit(0 if 0.5 < s < 0.9999 else 1)" || fail "SSIM of frames 9 and 10: $ssim9"
ssim_pass=$($py -c "print(float('$ssim9') - 1e-6)"); ssim_fail=$($py -c "print(float('$ssim9') + 1e-6)")

# compare with several goldens: any one matches; --json names which.
"$bin" compare g/f9.png g/f8.png g/last.png g/last.png --json > several.json || fail "several goldens: no match"
$py -c "import json; d=json.load(open('several.json')); assert d['matched'] == 2 and d['match'], d" || fail "several.json"
"$bin" compare g/f9.png g/f8.png g/last.png > /dev/null; [ $? -eq 1 ] || fail "several goldens, none matching: not exit 1"
"$bin" compare g/aliased.png g/last.png --threshold 16 --antialias --max-bad-pixels "$aa_left" > /dev/null ||
  fail "compare --antialias at its budget"

# Each tolerance at its edge (passes) and one step past it (fails).
cat > suite.toml <<TOML
# the tolerances at their edges
[[case]]
name = "threshold-16"
run = "run/run.h5"
golden = "g/grey16.png"
threshold = 16
[[case]]
name = "threshold-15"
run = "run/run.h5"
golden = "g/grey16.png"
threshold = 15
[[case]]
name = "budget-at"
run = "run/run.h5"
golden = "g/f9.png"
max_bad_pixels = $bad9
[[case]]
name = "budget-past"
run = "run/run.h5"
golden = "g/f9.png"
max_bad_pixels = $((bad9 - 1))
[[case]]
name = "antialias-on"
run = "run/run.h5"
golden = "g/aliased.png"
threshold = 16
antialias = true
max_bad_pixels = $aa_left
[[case]]
name = "antialias-off"
run = "run/run.h5"
golden = "g/aliased.png"
threshold = 16
max_bad_pixels = $aa_left
[[case]]
name = "ssim-at"
run = "run/run.h5"
golden = "g/f9.png"
threshold = 255
min_ssim = $ssim_pass
[[case]]
name = "ssim-past"
run = "run/run.h5"
golden = "g/f9.png"
threshold = 255
min_ssim = $ssim_fail
[[case]]
name = "several-one-matches"
run = "run/run.h5"
golden = ["g/f9.png", "g/last.png"]
[[case]]
name = "several-none-match"
run = "run/run.h5"
golden = ["g/f9.png", "g/f8.png"]
[[case]]
name = "frame-from-the-end"
run = "run/run.h5"
frame = -2
golden = "g/f9.png"
[[case]]
name = "by-time"
run = "run/run.h5"
time = 0.25  # s: the last frame
golden = "g/last.png"
[[case]]
name = "set-look"
run = "run/run.h5"
set = ['species.small.color="#101010"']
golden = "g/grey16.png"
threshold = 0
TOML
"$bin" regress suite.toml > out.txt 2> err.txt; code=$?
[ $code -eq 1 ] || { cat out.txt err.txt; fail "suite with failing cases exited $code"; }
for c in threshold-16 budget-at antialias-on ssim-at several-one-matches frame-from-the-end by-time set-look; do
  grep -qx "pass     $c" out.txt || { cat out.txt; fail "$c did not pass"; }
done
for c in threshold-15 budget-past antialias-off ssim-past several-none-match; do
  grep -q "^FAIL     $c: " out.txt || { cat out.txt; fail "$c did not fail"; }
done
grep -q "^FAIL     threshold-15: .*max difference 16 levels" out.txt || fail "threshold-15's numbers: $(grep threshold-15 out.txt)"
grep -q "regress: 13 cases, 8 passed, 5 failed, 0 missing a golden, 0 errors" out.txt || fail "summary: $(tail -2 out.txt)"
grep -q "granmovie regress suite.toml --update" out.txt || fail "no hint of --update"

# -j 2 gives the verdicts of -j 1.
"$bin" regress suite.toml -j 2 > out2.txt; [ $? -eq 1 ] || fail "-j 2 exit"
diff <(grep -E '^(pass|FAIL)' out.txt | sort) <(grep -E '^(pass|FAIL)' out2.txt | sort) || fail "-j 2 disagrees with -j 1"

# The JUnit file and the report.
"$bin" regress suite.toml --junit junit.xml --report report -j 2 > /dev/null; [ $? -eq 1 ] || fail "exit with --junit"
$py - <<'PY' || fail "junit.xml"
import xml.etree.ElementTree as ET
root = ET.parse("junit.xml").getroot()
suite = root.find("testsuite")
cases = suite.findall("testcase")
assert len(cases) == 13 and suite.get("tests") == "13" and suite.get("failures") == "5", (len(cases), suite.attrib)
failed = {c.get("name"): c.find("failure") for c in cases if c.find("failure") is not None}
assert set(failed) == {"threshold-15", "budget-past", "antialias-off", "ssim-past", "several-none-match"}, failed
assert "max difference 16 levels" in failed["threshold-15"].get("message")
assert "g/f8.png: rms" in failed["several-none-match"].text
assert "SSIM" in failed["ssim-past"].get("message")
assert all(float(c.get("time")) >= 0 for c in cases)
PY
[ -f report/index.html ] || fail "no report/index.html"
for c in threshold-15 budget-past antialias-off ssim-past several-none-match; do
  for kind in expected actual diff; do [ -s "report/$c.$kind.png" ] || fail "report: no $c.$kind.png"; done
  grep -q "src=\"$c.actual.png\"" report/index.html || fail "report: $c's actual image not linked relatively"
done
[ ! -e report/threshold-16.actual.png ] || fail "report: images of a passing case"
grep -q '<details id="passing">' report/index.html || fail "report: passing cases not collapsed"
"$bin" compare report/threshold-15.expected.png g/grey16.png --threshold 0 > /dev/null || fail "report: expected image is not the golden"
"$bin" compare report/threshold-15.actual.png g/last.png --threshold 0 > /dev/null || fail "report: actual image is not the frame"

# Missing goldens, and --update: only failing and missing cases rewritten.
mkdir u && cp g/last.png u/pass.png && cp g/f9.png u/fail.png
cat > update.toml <<'TOML'
[[case]]
name = "passes"
run = "run/run.h5"
golden = "u/pass.png"
[[case]]
name = "fails"
run = "run/run.h5"
golden = "u/fail.png"
[[case]]
name = "missing"
run = "run/run.h5"
frame = 3
golden = "u/new/missing.png"
TOML
"$bin" regress update.toml > out.txt; [ $? -eq 1 ] || fail "missing golden: not exit 1"
grep -q "^MISSING  missing: no golden: u/new/missing.png does not exist (granmovie regress --update writes it)" out.txt ||
  fail "missing message: $(cat out.txt)"
before=$(stat -c '%i %Y %s' u/pass.png); sleep 1
"$bin" regress update.toml --update > out.txt || fail "--update exited $?"
[ "$(grep -c '^updated' out.txt)" -eq 2 ] && grep -qx "updated  fails: u/fail.png" out.txt &&
  grep -qx "updated  missing: u/new/missing.png" out.txt || fail "--update listed: $(cat out.txt)"
[ "$(stat -c '%i %Y %s' u/pass.png)" = "$before" ] || fail "--update touched a passing case's golden"
cmp -s u/fail.png g/last.png || fail "--update did not write the failing case's image as drawn by render"
"$bin" render run/run.h5 --frame 3 -o f3.png && cmp -s u/new/missing.png f3.png || fail "--update's new golden differs from render's"
"$bin" regress update.toml > /dev/null || fail "after --update the suite does not pass"

# Scene cases: run once, then taken from the cache.
cat > scenes.toml <<'TOML'
[[case]]
name = "scene-last"
scene = "scene.toml"
golden = "g/last.png"
TOML
"$bin" regress scenes.toml --cache cache > out.txt || fail "scene case: $(cat out.txt)"
grep -q "^regress: running scene.toml" out.txt || fail "the scene was not run"
"$bin" regress scenes.toml --cache cache > out.txt || fail "scene case, cached"
grep -q "running" out.txt && fail "the scene ran again: $(cat out.txt)"
[ "$(ls cache)" != "" ] || fail "no cache folder"

# Run files absent or damaged: that case is an error (exit 2, named), the others still run.
head -c 20000 run/run.h5 > damaged.h5
cat > broken.toml <<'TOML'
[[case]]
name = "fine"
run = "run/run.h5"
golden = "g/last.png"
[[case]]
name = "absent"
run = "no/such.h5"
golden = "g/last.png"
[[case]]
name = "damaged"
run = "damaged.h5"
golden = "g/last.png"
[[case]]
name = "beyond"
run = "run/run.h5"
frame = -12
golden = "g/last.png"
[[case]]
name = "bad-scene"
scene = "bad-scene.toml"
golden = "g/last.png"
TOML
printf 'title = "x"\nnonsense = 1\n' > bad-scene.toml
"$bin" regress broken.toml --junit broken.xml > out.txt 2> err.txt; code=$?
[ $code -eq 2 ] || fail "absent and damaged run files: exit $code"
grep -qx "pass     fine" out.txt || fail "the good case did not run: $(cat out.txt)"
grep -q "^granmovie regress: case absent (broken.toml:5): .*no/such.h5" err.txt || fail "absent: $(cat err.txt)"
grep -q "^granmovie regress: case damaged (broken.toml:9): .*damaged.h5" err.txt || fail "damaged: $(cat err.txt)"
grep -q "^granmovie regress: case beyond (broken.toml:13): frame -12: the run has frames 0 to 10" err.txt ||
  fail "beyond: $(cat err.txt)"
grep -q "^granmovie regress: case bad-scene (broken.toml:18): scene bad-scene.toml: bad-scene.toml:1: box: missing" err.txt ||
  fail "bad scene: $(cat err.txt)"
$py -c "
import xml.etree.ElementTree as ET
s = ET.parse('broken.xml').getroot().find('testsuite')
assert s.get('errors') == '4' and len(s.findall('testcase/error')) == 4, s.attrib" || fail "broken.xml"

# Bad suites: file, line and key named, exit 2, nothing run.
bad() {  # bad 'TOML text' 'expected message'
  printf '%s\n' "$1" > bad.toml
  msg=$("$bin" regress bad.toml 2>&1); code=$?
  [ $code -eq 2 ] || fail "bad suite exited $code: $1"
  echo "$msg" | grep -qF -- "$2" || fail "bad suite: said '$msg', expected '$2'"
  [ "$(echo "$msg" | wc -l)" -eq 1 ] || fail "bad suite: more than one line: $msg"
}
case_head='[[case]]
name = "a"
run = "run/run.h5"'
bad 'threshold = 32' "bad.toml:1: case: missing; expected at least one [[case]]"
bad "$case_head" "case.golden: missing"
bad "$case_head
golden = \"x.png\"
threshold = 300" "bad.toml:5: case.threshold: expected a whole number of levels from 0 to 255, got 300"
bad "$case_head
golden = \"x.png\"
min_ssim = 2" "bad.toml:5: case.min_ssim: expected a structural similarity from -1 to 1"
bad "$case_head
golden = \"x.png\"
colour = 1" "bad.toml:5: case.colour: unknown key"
bad "$case_head
golden = []" "bad.toml:4: case.golden: expected a golden PNG's path (relative to the suite) or a list of them, got an empty list"
bad "$case_head
golden = \"x.jpg\"" "case.golden: expected PNG files"
bad "$case_head
golden = \"x.png\"
frame = 1
time = 0.1" "bad.toml:6: case.time: given with frame"
bad "$case_head
scene = \"s.toml\"
golden = \"x.png\"" "case.scene: given with run"
bad "$case_head
golden = \"x.png\"
[[case]]
name = \"a\"
run = \"run/run.h5\"
golden = \"y.png\"" "bad.toml:6: case.name: \"a\" is the name of an earlier case"
bad "[[case]]
name = \"a/b\"
run = \"r.h5\"
golden = \"x.png\"" "case.name: expected letters, digits"
bad "$case_head
golden = \"x.png\"
set = ['collisions.restitution=0.5']" "bad.toml:1: case a: set: --set collisions.restitution=0.5: only the look can change here"
bad "$case_head
golden = \"x.png\"
set = ['nonsense']" "case.set: expected key=value"
bad "max_bad_pixels = -1
$case_head
golden = \"x.png\"" "bad.toml:1: max_bad_pixels: expected a whole number of pixels, 0 or more"
bad "threshold = [" "bad.toml:1:"
"$bin" regress no-such-suite.toml 2> err.txt; [ $? -eq 2 ] || fail "absent suite: not exit 2"
grep -q "no-such-suite.toml" err.txt || fail "absent suite: $(cat err.txt)"
# A case's time outside the run's frames is refused, as render --time refuses it: exit 2, the case named.
printf '%s\n' '[[case]]' 'name = "too-late"' 'run = "run/run.h5"' 'time = 1e9' 'golden = "g/last.png"' > late.toml
"$bin" regress late.toml > out.txt 2> err.txt; [ $? -eq 2 ] || fail "a time outside the frames: not exit 2"
grep -q "too-late (late.toml:1): time 1e+09 s is outside the run's frames" err.txt || fail "a time outside the frames: $(cat err.txt)"
echo "regress ok"
