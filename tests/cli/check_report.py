#!/usr/bin/python3
"""granmovie regress --report, loaded in a real headless browser (Chromium).

    check_report.py GRANMOVIE_BIN_DIR SOURCE_DIR

A suite with passing, failing and missing cases writes its report; a copy of
index.html with a probe script first in its <head> is loaded by
`chromium --headless --dump-dom`. The probe records every script error and
every resource that failed to load (error events, captured), and after the
load event: each image's naturalWidth, whether the passing cases are
collapsed, and what the slider and the flip button do; it writes all that as
JSON into the DOM, which --dump-dom prints. The page must load, show every
image (naturalWidth > 0), have no console errors (Chromium's own log of
console messages is read too), and the controls must move between expected
and actual.

Exit 77 (skipped) when there is no Chromium.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

PROBE = r"""<script>
window.__probe = { errors: [] };
window.addEventListener('error', e => {
  const t = e.target;
  window.__probe.errors.push(t && t !== window && t.src ? 'failed to load ' + t.src : String(e.message));
}, true);
const consoleError = console.error;
console.error = (...a) => { window.__probe.errors.push('console.error: ' + a.join(' ')); consoleError(...a); };
window.addEventListener('load', () => {
  const p = window.__probe;
  p.images = [...document.images].map(i => ({ src: i.getAttribute('src'), width: i.naturalWidth }));
  p.passingOpen = document.getElementById('passing').open;
  p.rows = document.querySelectorAll('tr').length;
  p.controls = [...document.querySelectorAll('.compare')].map(box => {
    const range = box.querySelector('input'), over = box.querySelector('img.over');
    const seen = [];
    for (const v of [0, 100, 30]) {
      range.value = v;
      range.dispatchEvent(new Event('input'));
      seen.push(over.style.clipPath + ' / ' + box.querySelector('.showing').textContent);
    }
    box.querySelector('button').click();
    seen.push(over.style.clipPath);
    box.querySelector('button').click();
    seen.push(over.style.clipPath);
    return seen;
  });
  const out = document.createElement('pre');
  out.id = 'probe';
  out.textContent = JSON.stringify(p);
  document.body.appendChild(out);
});
</script>
"""


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def main():
    browser = chromium()
    if not browser:
        print("SKIP: no chromium on this machine (tools/install-deps installs it)")
        sys.exit(77)
    granmovie = os.path.join(sys.argv[1], "granmovie")
    scene = os.path.join(sys.argv[2], "assets/scenes/tests/small_mixture.toml")
    with tempfile.TemporaryDirectory(prefix="granmovie-report-") as work:
        def run(*args, ok=(0,)):
            p = subprocess.run([granmovie, *args], cwd=work, capture_output=True, text=True, timeout=120)
            if p.returncode not in ok:
                sys.exit(f"FAIL: granmovie {' '.join(args)} exited {p.returncode}: {p.stderr}")
            return p

        run("run", scene, "-o", "run", "--quiet")
        os.mkdir(os.path.join(work, "g"))
        run("render", "run/run.h5", "-o", "g/last.png")
        run("render", "run/run.h5", "--frame", "9", "-o", "g/f9.png")
        run("render", "run/run.h5", "-o", "g/aliased.png", "--set", "render.antialias=false")
        with open(os.path.join(work, "suite.toml"), "w") as f:
            f.write("""
[[case]]
name = "passes"
run = "run/run.h5"
golden = "g/last.png"
[[case]]
name = "other-frame"
run = "run/run.h5"
golden = "g/f9.png"
[[case]]
name = "edges"
run = "run/run.h5"
golden = "g/aliased.png"
antialias = true
[[case]]
name = "no-golden-yet"
run = "run/run.h5"
golden = "g/none.png"
""")
        run("regress", "suite.toml", "--report", "report with space", ok=(1,))
        folder = os.path.join(work, "report with space")
        page = open(os.path.join(folder, "index.html"), encoding="utf-8").read()
        probed = page.replace("<head>\n", "<head>\n" + PROBE, 1)
        assert probed != page, "no <head> in the report"
        probe_path = os.path.join(folder, "probe.html")
        with open(probe_path, "w", encoding="utf-8") as f:
            f.write(probed)
        profile = os.path.join(work, "chromium-profile")
        p = subprocess.run(
            [browser, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-extensions",
             f"--user-data-dir={profile}", "--enable-logging=stderr", "--v=0", "--virtual-time-budget=5000",
             "--dump-dom", "file://" + probe_path.replace(" ", "%20")],
            capture_output=True, text=True, timeout=120)
        failures = []
        match = re.search(r'<pre id="probe">(.*?)</pre>', p.stdout, re.S)
        if p.returncode != 0 or not match:
            print(p.stdout[-2000:], p.stderr[-4000:])
            sys.exit(f"FAIL: chromium exited {p.returncode} without the probe's record")
        text = match.group(1).replace("&quot;", '"').replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&")
        probe = json.loads(text)
        print("probe:", json.dumps(probe, indent=1))
        if probe["errors"]:
            failures.append(f"errors in the page: {probe['errors']}")
        console = [l for l in p.stderr.splitlines() if "CONSOLE" in l]
        if console:
            failures.append(f"console messages: {console}")
        images = probe["images"]
        # other-frame and edges: expected, actual, diff, and the two in the slider; no-golden-yet: actual.
        if len(images) != 2 * 5 + 1:
            failures.append(f"{len(images)} images, expected 11: {images}")
        for im in images:
            if im["width"] <= 0:
                failures.append(f"image not shown: {im['src']}")
            if "/" in im["src"] or ":" in im["src"]:
                failures.append(f"image not linked relatively: {im['src']}")
        if probe["passingOpen"]:
            failures.append("the passing cases are not collapsed")
        for seen in probe["controls"]:
            want = ["inset(0px 100% 0px 0px) / expected", "inset(0px 0% 0px 0px) / actual"]
            if seen[:2] != want and [s.replace("0px", "0") for s in seen[:2]] != [w.replace("0px", "0") for w in want]:
                failures.append(f"slider: {seen}")
            if seen[3] == seen[4]:
                failures.append(f"flip does not change the image shown: {seen}")
        if len(probe["controls"]) != 2:
            failures.append(f"{len(probe['controls'])} expected/actual controls, expected 2 (the failing cases)")
        for f in failures:
            print("FAIL:", f)
        if failures:
            sys.exit(1)
        print("report ok: loaded in chromium, every image shown, no console errors")


if __name__ == "__main__":
    main()
