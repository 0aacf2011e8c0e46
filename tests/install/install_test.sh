#!/usr/bin/env bash
# install_test.sh BUILD_DIR SOURCE_DIR: cmake --install into a fresh prefix,
# moved elsewhere afterwards (an installed tree must be relocatable), then:
#  - nothing installed names the source or build tree (no path compiled in,
#    RUNPATHs relative to $ORIGIN);
#  - the installed program runs from another folder with GRANMOVIE_ASSETS
#    unset, and, when this runs as root, with the source and build trees hidden
#    under an empty tmpfs in a mount namespace of its own: a run, a render, a
#    figure (the font), profiles (the plot script) and an export;
#  - the font falls back to share/granmovie/fonts/ when fontconfig has none,
#    and its absence is one clear error;
#  - examples/image-regression builds against the prefix through
#    find_package(granmovie) and gives the verdict and difference image of
#    granmovie compare; its suite, added with granmovie_add_image_regression,
#    passes under ctest, and fails once a golden is wrong.
set -u
fail() { echo "FAIL: $*"; exit 1; }

# What the installed program must do with nothing but PREFIX, run in DIR
# (also called as install_test.sh --use PREFIX DIR, in the mount namespace).
use_installed() {
  local prefix=$1 dir=$2 g="$1/bin/granmovie"
  cd "$dir" || fail "cd $dir"
  env -u GRANMOVIE_ASSETS "$g" --version | grep -qx "granmovie [0-9.]*" || fail "--version"
  env -u GRANMOVIE_ASSETS "$g" run scene.toml -o run --quiet || fail "installed run"
  env -u GRANMOVIE_ASSETS "$g" render run/run.h5 -o snap.png || fail "installed render"
  env -u GRANMOVIE_ASSETS "$g" figure run/run.h5 run/run.h5 --labels a b -o figure.png || fail "installed figure"
  env -u GRANMOVIE_ASSETS "$g" profiles run/run.h5 -o profiles.png || fail "installed profiles (plot script)"
  env -u GRANMOVIE_ASSETS "$g" export run/run.h5 -o run.gsd || fail "installed export"
  [ -s snap.png ] && [ -s figure.png ] && [ -s profiles.png ] && [ -s run.gsd ] || fail "installed outputs missing"
  # The Python module, when built: imported from the prefix's Python folder, a short run drawn
  # (its libraries and the font found relative to itself).
  if [ -d "$prefix/lib/python3/dist-packages/granmovie" ]; then
    env -u GRANMOVIE_ASSETS PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c '
import sys, granmovie as gm
assert gm.__file__.startswith(sys.argv[1]), gm.__file__
sim = gm.Simulation(gm.Scene.load("scene.toml", set=["run.duration=0.02"]))
sim.run()
gm.write_png(gm.render(sim.frame()), "python.png")' "$prefix" && [ -s python.png ] || fail "the installed Python module"
  fi
  # Without fontconfig's DejaVu Sans the shipped copy is used.
  printf '<?xml version="1.0"?>\n<fontconfig></fontconfig>\n' > no-fonts.conf
  FONTCONFIG_FILE="$dir/no-fonts.conf" env -u GRANMOVIE_ASSETS "$g" figure run/run.h5 -o figure-shipped.png 2>/dev/null ||
    fail "figure with the shipped font"
}
if [ "${1:-}" = "--use" ]; then use_installed "$2" "$3"; exit 0; fi

build=$(cd "$1" && pwd); src=$(cd "$2" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/granmovie-install-XXXXXX") || exit 2
[ "${GRANMOVIE_KEEP_TEMP:-0}" = 1 ] || trap 'rm -rf "$work"' EXIT

prefix="$work/prefix"
"${CMAKE:-cmake}" --install "$build" --prefix "$prefix" >/dev/null || fail "cmake --install"
moved="$work/elsewhere/granmovie"
mkdir -p "$work/elsewhere" && mv "$prefix" "$moved" || fail "moving the prefix"

# What is installed.
for f in bin/granmovie include/granmovie/frame.hpp include/granmovie/render/png_file.hpp \
         include/granmovie/sim/simulation.hpp include/granmovie/scene/scene_file.hpp include/granmovie/io/run_reader.hpp \
         lib/cmake/granmovie/granmovieConfig.cmake lib/cmake/granmovie/granmovieConfigVersion.cmake \
         share/granmovie/fonts/DejaVuSans.ttf share/granmovie/python/plot_profiles.py share/granmovie/python/runfile.py \
         share/granmovie/scenes/paper/r0.95_T1.toml share/granmovie/scenes/movies/clustering.toml \
         share/granmovie/sweeps/slurm-sweep.sh; do
  [ -e "$moved/$f" ] || fail "not installed: $f"
done
ls "$moved"/lib/libgranmovie_render.so.* >/dev/null 2>&1 || fail "no libgranmovie_render.so"
find "$moved/include" -name '*.hpp' | grep -q '/src/' && fail "a private header installed"
# No path of the source or build tree anywhere in what is installed.
if grep -rlF -e "$src" -e "$build" "$moved" >/dev/null 2>&1; then
  fail "installed files name the source or build tree: $(grep -rlF -e "$src" -e "$build" "$moved" | tr '\n' ' ')"
fi
# The Python module where the build made one (python/CMakeLists.txt).
python_module=()
if [ -d "$build/python/granmovie" ]; then
  for f in __init__.py __init__.pyi py.typed; do
    [ -e "$moved/lib/python3/dist-packages/granmovie/$f" ] || fail "not installed: lib/python3/dist-packages/granmovie/$f"
  done
  python_module=("$moved"/lib/python3/dist-packages/granmovie/_granmovie.*.so)
  [ -e "${python_module[0]}" ] || fail "not installed: the Python extension _granmovie"
fi
for elf in "$moved"/bin/granmovie "$moved"/lib/libgranmovie_*.so.* "${python_module[@]}"; do
  runpath=$(readelf -d "$elf" | sed -n 's/.*R\(UN\)\{0,1\}PATH.*\[\(.*\)\]/\2/p')
  case "$runpath" in
    '$ORIGIN'*) ;;
    *) fail "$elf: RUNPATH '$runpath' is not relative to \$ORIGIN" ;;
  esac
done

# The installed program, from another folder, with nothing of this checkout.
mkdir -p "$work/use" && cp "$src/assets/scenes/tests/small_mixture.toml" "$work/use/scene.toml"
cp "$0" "$work/install_test.sh"
if [ "$(id -u)" -eq 0 ] && unshare -m --propagation private true 2>/dev/null; then
  # The source tree (and the build tree, inside it or not) under empty tmpfs mounts.
  unshare -m --propagation private sh -c '
    mount -t tmpfs granmovie-hidden "$2" && mount -t tmpfs granmovie-hidden "$1" &&
    [ -z "$(ls -A "$1")" ] && exec "$3" --use "$4" "$5"' sh "$src" "$build" "$work/install_test.sh" "$moved" "$work/use" ||
    fail "the installed program with the source and build trees hidden"
  echo "install: ran with the source and build trees hidden"
else
  (use_installed "$moved" "$work/use") || exit 1
  echo "install: ran from another folder (not root: the trees stay visible)"
fi
# Without any DejaVu Sans: one clear error.
rm "$moved/share/granmovie/fonts/DejaVuSans.ttf"
msg=$(cd "$work/use" && FONTCONFIG_FILE="$work/use/no-fonts.conf" env -u GRANMOVIE_ASSETS "$moved/bin/granmovie" \
        figure run/run.h5 -o nofont.png 2>&1); code=$?
[ $code -eq 2 ] || fail "figure without a font exited $code"
echo "$msg" | grep -q "^granmovie figure: cannot find granmovie's data file fonts/DejaVuSans.ttf" || fail "message: $msg"
cp "$src/assets/fonts/DejaVuSans.ttf" "$moved/share/granmovie/fonts/"

# The consumer example against the moved prefix.
"${CMAKE:-cmake}" -S "$src/examples/image-regression" -B "$work/example" -DCMAKE_PREFIX_PATH="$moved" -DCMAKE_BUILD_TYPE=Release \
  >"$work/example.log" 2>&1 || { cat "$work/example.log"; fail "configuring the example"; }
"${CMAKE:-cmake}" --build "$work/example" >>"$work/example.log" 2>&1 || { cat "$work/example.log"; fail "building the example"; }
example="$work/example/image-regression"
g="$moved/bin/granmovie"
cd "$work/use" || exit 2
"$g" render run/run.h5 --frame 0 -o first.png || fail "render frame 0"
"$example" snap.png snap.png > same.txt; [ $? -eq 0 ] || fail "identical images: example did not exit 0"
"$g" compare snap.png snap.png > same-compare.txt || fail "identical images: compare did not exit 0"
cmp -s same.txt same-compare.txt || fail "identical images: the example says '$(cat same.txt)', compare '$(cat same-compare.txt)'"
"$example" snap.png first.png --diff diff-example.png > differ.txt; [ $? -eq 1 ] || fail "different images: example did not exit 1"
"$g" compare snap.png first.png --diff diff-compare.png > differ-compare.txt; [ $? -eq 1 ] || fail "compare did not exit 1"
cmp -s differ.txt differ-compare.txt || fail "different images: '$(cat differ.txt)' against '$(cat differ-compare.txt)'"
cmp -s diff-example.png diff-compare.png || fail "the example's difference image differs from granmovie compare's"
"$example" snap.png first.png --threshold 255 >/dev/null || fail "--threshold 255 should match"
"$example" snap.png none.png 2>/dev/null; [ $? -eq 2 ] || fail "a missing file should exit 2"
"$g" render run/run.h5 -o small.png --set render.width=64 --set render.height=64 || fail "render small"
msg=$("$example" snap.png small.png 2>&1); [ $? -eq 2 ] || fail "different sizes should exit 2"
echo "$msg" | grep -q "sizes differ" || fail "message: $msg"

# The example's image-regression suite through the package's CMake function.
"${CTEST:-ctest}" --test-dir "$work/example" --output-on-failure >"$work/example-ctest.log" 2>&1 ||
  { cat "$work/example-ctest.log"; fail "the example's suite under ctest"; }
grep -q "example.goldens .*Passed" "$work/example-ctest.log" || { cat "$work/example-ctest.log"; fail "no example.goldens test"; }
[ -f "$work/example/example.goldens-report/index.html" ] && [ -f "$work/example/example.goldens.junit.xml" ] ||
  fail "the example's test left no report or JUnit file in its build tree"
# A wrong golden fails the test.
cp -r "$src/examples/image-regression" "$work/example-wrong"
cp "$work/example-wrong/goldens/first-frame-by-speed.png" "$work/example-wrong/goldens/last-frame.png"
"${CMAKE:-cmake}" -S "$work/example-wrong" -B "$work/example-wrong-build" -DCMAKE_PREFIX_PATH="$moved" \
  >"$work/example-wrong.log" 2>&1 || { cat "$work/example-wrong.log"; fail "configuring the example (wrong golden)"; }
"${CTEST:-ctest}" --test-dir "$work/example-wrong-build" -R example.goldens --output-on-failure \
  >>"$work/example-wrong.log" 2>&1 && { cat "$work/example-wrong.log"; fail "a wrong golden passed the example's suite"; }
grep -q "example.goldens .*\*\*\*Failed" "$work/example-wrong.log" && grep -q "^FAIL     last-frame: " "$work/example-wrong.log" ||
  { cat "$work/example-wrong.log"; fail "the example's suite with a wrong golden did not fail on it"; }
echo "install ok"
