#!/usr/bin/env python3
"""Tests of `tetherbench report` (docs/reports.md) on three quick built-in
cases and two synthetic third-party result sets made at test time from the
suite's own records (tetherbench run, tests/cli/data/csv-edit.awk):

  edited/   synthetic-edited: libration-in-1km with the subsatellite's mass
            metadata edited to 501 kg (its metadata check must fail),
            modes-longitudinal-fixed as run (passes), no libration-out-tss
            record (not run), and no-such-case.csv (a file named after no
            case: noted, not checked)
  loose/    synthetic-loose: libration-in-1km from erk at rtol 1e-3, 2.2e-6
            off the libration frequency (omega_libration must fail)

usage: report_test.py TEST EXE WORKDIR DATA AWK [CHROMIUM]
(DATA: tests/cli/data/report, the manifests; AWK: tests/cli/data/csv-edit.awk)
TEST: basic, third-party, no-gnuplot, deterministic, chromium.
The working directory is emptied first. Exit 0: passed; a message and exit 1:
failed; "SKIPPED: ..." and exit 0 when chromium is not installed.
"""
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import time
import zlib

CASES = ["libration-in-1km", "libration-out-tss", "modes-longitudinal-fixed"]
# the column each case's checks read, in check order: one plot each
PLOTS = {"libration-in-1km": ["line.theta"], "libration-out-tss": ["line.phi"],
         "modes-longitudinal-fixed": ["upper.x"]}


def fail(msg):
    print("FAILED: " + msg)
    sys.exit(1)


def expect(cond, msg):
    if not cond:
        fail(msg)


def run(args, rc=0, env=None, cwd=None):
    p = subprocess.run(args, capture_output=True, text=True, env=env, cwd=cwd)
    if rc is not None and p.returncode != rc:
        fail("%s: exit %d, expected %d\nstdout:\n%s\nstderr:\n%s" % (" ".join(args), p.returncode, rc, p.stdout,
                                                                    p.stderr))
    return p


def make_sets(exe, data, awk):
    os.makedirs("edited")
    os.makedirs("loose")
    shutil.copy(os.path.join(data, "edited.yaml"), "edited/manifest.yaml")
    shutil.copy(os.path.join(data, "loose.yaml"), "loose/manifest.yaml")
    run([exe, "run", "libration-in-1km", "--quiet", "-o", "own-1km.csv"])
    with open("edited/libration-in-1km.csv", "w") as out:
        subprocess.run(["awk", "-v", "op=set-meta", "-v", "name=body.subsatellite.mass", "-v", "value=501", "-f", awk,
                        "own-1km.csv"], stdout=out, check=True)
    run([exe, "run", "modes-longitudinal-fixed", "--quiet", "-o", "edited/modes-longitudinal-fixed.csv"])
    shutil.copy("own-1km.csv", "edited/no-such-case.csv")
    run([exe, "run", "libration-in-1km", "--quiet", "--integrator", "erk", "--rtol", "1e-3", "-o",
         "loose/libration-in-1km.csv"])


def report(exe, out, sets=True, jobs=None, env=None, rc=None):
    args = [exe, "report"] + CASES + ["-o", out]
    if sets:
        args += ["--simulator", "edited", "--simulator", "loose"]
    if jobs:
        args += ["--jobs", str(jobs)]
    return run(args, rc=rc, env=env)


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def svg_count(html):
    return len(re.findall(r"<svg\b", html))


def check_no_network(html):
    # self-contained: no scripts, no external style sheets, images or links
    expect("<script" not in html.lower(), "the page has a script")
    expect(not re.search(r"""(src|href)\s*=\s*["']?(https?:|//)""", html), "the page refers to the network")
    expect("<link" not in html, "the page links a resource")


def test_basic(exe, data, awk):
    p = report(exe, "r.html", sets=False, rc=0)
    expect(p.stdout == "tetherbench: 3 passed, 0 failed, 0 could not be checked, 0 not run\n"
           "wrote r.html, r.json, r.md\n", "stdout:\n" + p.stdout)
    expect(p.stderr == "", "stderr:\n" + p.stderr)
    html, md, js = read("r.html"), read("r.md"), json.loads(read("r.json"))
    check_no_network(html)
    expect([c["case"] for c in js["cases"]] == CASES, "cases in the order given")
    expect([s["name"] for s in js["simulators"]] == ["tetherbench"], "one simulator")
    own = js["simulators"][0]
    expect((own["passed"], own["failed"], own["errors"], own["not_run"]) == (3, 0, 0, 0), "counts %s" % own)
    expect(own["cpu_per_orbit_10_masses"] == "measured", "the suite's figure is measured, not typed in")
    expect(own["attributes"]["SL"] == "x" and own["attributes"]["NG"] == "C" and own["attributes"]["SFE"] == "",
           "attributes %s" % own["attributes"])
    t = js["timing"]["cpu_per_orbit_10_masses"]
    # one orbit of 10 masses takes about 0.2 s here; 0 or a minute would be a wrong measurement
    expect(t is not None and 1e-3 < t < 60, "CPU per orbit %r" % t)
    for c in js["cases"]:
        expect([p["column"] for p in c["plots"]] == PLOTS[c["case"]], "plots of %s" % c["case"])
        expect(all(p["drawn"] for p in c["plots"]), "every plot drawn")
        r = c["results"][0]
        expect(r["result"] == "pass" and r["checks"] and all(k["passed"] for k in r["checks"]), "%s passes" % c["case"])
    expect(js["gnuplot"] is True, "gnuplot found")
    expect(svg_count(html) == 3, "%d svg elements, 3 plots" % svg_count(html))
    # the sections
    for h in ['id="summary"', 'id="simulators"', 'id="attributes"', 'id="cases"', 'id="timing"',
              'id="case-libration-in-1km"', 'id="case-libration-out-tss"', 'id="case-modes-longitudinal-fixed"']:
        expect(h in html, "no %s in the page" % h)
    expect(html.count('<td class="pass">pass</td>') == 3 + sum(len(r["checks"]) for c in js["cases"]
                                                                 for r in c["results"]),
           "a pass cell per case and per check")
    expect("| passed | 3 |" in md and "### libration-in-1km" in md, "the Markdown summary")
    # CPU per orbit: in the timing section only
    expect(html.count("CPU seconds per orbit with 10 masses") == 1, "the measured figure once")
    expect(html.index("CPU seconds per orbit") > html.index("<!-- timing:begin -->"), "in the timing section")


def expected_sets_stdout(name):
    return ("tetherbench: 3 passed, 0 failed, 0 could not be checked, 0 not run\n"
            "synthetic-edited: 1 passed, 1 failed, 0 could not be checked, 1 not run\n"
            "synthetic-loose: 0 passed, 1 failed, 0 could not be checked, 2 not run\n"
            "wrote %s.html, %s.json, %s.md\n" % (name, name, name))


NOTE_UNKNOWN = "edited/no-such-case.csv: no case of that id (not checked)\n"


def test_third_party(exe, data, awk):
    make_sets(exe, data, awk)
    p = report(exe, "r.html", rc=1)  # 1: a check failed (on a third party's record)
    expect(p.stdout == expected_sets_stdout("r"), "stdout:\n" + p.stdout)
    expect(p.stderr == NOTE_UNKNOWN, "stderr:\n" + p.stderr)
    html, md, js = read("r.html"), read("r.md"), json.loads(read("r.json"))
    check_no_network(html)
    expect([s["name"] for s in js["simulators"]] == ["tetherbench", "synthetic-edited", "synthetic-loose"], "names")
    expect(js["not_checked"] == ["edited/no-such-case.csv"], "not checked %s" % js["not_checked"])
    res = {c["case"]: {r["simulator"]: r for r in c["results"]} for c in js["cases"]}
    expect(res["libration-in-1km"]["synthetic-edited"]["result"] == "fail", "edited 1km fails")
    meta = [k for k in res["libration-in-1km"]["synthetic-edited"]["checks"] if k["name"] == "metadata"]
    expect(len(meta) == 1 and not meta[0]["passed"], "the metadata check fails")
    expect(meta[0]["measured"] == 501 and meta[0]["expected"] == 500, "metadata %s" % meta[0])
    loose = {k["name"]: k for k in res["libration-in-1km"]["synthetic-loose"]["checks"]}
    expect(not loose["omega_libration"]["passed"], "the loose record fails omega_libration")
    # erk at rtol 1e-3 is 2.2e-6 off here, the tolerance 1e-7: over 10 tolerances
    expect(loose["omega_libration"]["rel_error"] > 10 * loose["omega_libration"]["tolerance"],
           "loose error %r" % loose["omega_libration"]["rel_error"])
    expect(res["modes-longitudinal-fixed"]["synthetic-edited"]["result"] == "pass", "the unedited copy passes")
    for sim, case in [("synthetic-edited", "libration-out-tss"), ("synthetic-loose", "libration-out-tss"),
                      ("synthetic-loose", "modes-longitudinal-fixed")]:
        expect(res[case][sim]["result"] == "not run" and res[case][sim]["checks"] == [], "%s %s not run" % (sim, case))
    # the report's numbers are validate's, to the last digit (the same engine)
    v = json.loads(run([exe, "validate", "modes-longitudinal-fixed", "edited/modes-longitudinal-fixed.csv", "--json"])
                   .stdout)
    got = res["modes-longitudinal-fixed"]["synthetic-edited"]["checks"]
    expect([(k["name"], k["measured"], k["expected"], k["rel_error"], k["tolerance"]) for k in got] ==
           [(k["name"], k["measured"], k["expected"], k["rel_error"], k["tolerance"]) for k in v["checks"]],
           "report and validate disagree")
    # the page: the summary's columns, the failing cells, not-run cells, the unused file, 3 plots
    summary = html[html.index('id="summary"'):html.index('class="overview"')]
    expect(re.search(r"<tr><td>failed</td><td class=\"n\">0</td><td class=\"n\">1</td><td class=\"n\">1</td></tr>",
                     summary), "the summary's failed row")
    expect(re.search(r"<tr><td>not run</td><td class=\"n\">0</td><td class=\"n\">1</td><td class=\"n\">2</td></tr>",
                     summary), "the summary's not-run row")
    expect(html.count('<td class="fail">FAIL</td>') == 3, "metadata (edited), omega_libration and "
           "omega_linearised (loose): %d FAIL cells" % html.count('<td class="fail">FAIL</td>'))
    expect("edited/no-such-case.csv: named after no case of this report" in html, "the unused file")
    expect(svg_count(html) == 3, "%d svg elements" % svg_count(html))
    # libration-in-1km's plot overlays the three simulators
    first = html[html.index('id="case-libration-in-1km"'):html.index('id="case-libration-out-tss"')]
    for name in ["tetherbench", "synthetic-edited", "synthetic-loose"]:
        expect(re.search(r"<text>%s</text>" % name, first), "%s in the plot's key" % name)
    expect("| metadata | synthetic-edited | 501 | 500 |" in md, "the Markdown table's metadata row")


def test_no_gnuplot(exe, data, awk):
    env = dict(os.environ, PATH="/nonexistent")  # gnuplot (and everything else) not found
    p = report(os.path.abspath(exe), "r.html", sets=False, env=env, rc=0)
    expect(p.stderr == "gnuplot was not found on PATH: the report has no plots (install gnuplot-nox, "
           "scripts/install-deps)\n", "stderr:\n" + p.stderr)
    html, md, js = read("r.html"), read("r.md"), json.loads(read("r.json"))
    expect(js["gnuplot"] is False, "gnuplot reported found")
    expect(svg_count(html) == 0, "svg without gnuplot")
    expect(html.count("not drawn: gnuplot was not found on PATH (install gnuplot-nox)") == 3, "a message per plot")
    expect(md.count("not drawn: gnuplot was not found on PATH") == 3, "the Markdown says so too")
    expect(all(not p["drawn"] for c in js["cases"] for p in c["plots"]), "plots drawn without gnuplot")
    expect(js["simulators"][0]["passed"] == 3, "the checks do not need gnuplot")


def strip_timing(text, kind):
    if kind == "json":
        lines = [l for l in text.split("\n") if not l.startswith('"timing":')]
        expect(len(lines) == text.count("\n"), "one timing line in the JSON")
        return "\n".join(lines)
    expect(text.count("<!-- timing:begin -->") == 1 and text.count("<!-- timing:end -->") == 1, "one timing section")
    return re.sub(r"<!-- timing:begin -->.*<!-- timing:end -->", "", text, flags=re.S)


def test_deterministic(exe, data, awk):
    make_sets(exe, data, awk)
    a = report(exe, "a.html", jobs=1, rc=1)
    b = report(exe, "b.html", jobs=2, rc=1)
    expect(a.stdout.replace("a.", "b.") == b.stdout and a.stderr == b.stderr, "the runs said different things")
    for ext in ["html", "json", "md"]:
        x, y = read("a." + ext), read("b." + ext)
        sx, sy = strip_timing(x, ext), strip_timing(y, ext)
        expect(sx == sy, "a.%s and b.%s differ outside the timing section" % (ext, ext))
        # the timing section is small: the rest of the report is compared
        expect(len(x) - len(sx) < 2000, "the timing section of a.%s is %d bytes" % (ext, len(x) - len(sx)))


def png_pixels(path):
    """(width, height, rows of RGB(A) bytes) of an 8-bit RGB or RGBA PNG."""
    with open(path, "rb") as f:
        data = f.read()
    expect(data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG")
    pos, idat = 8, b""
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    expect(depth == 8 and ctype in (2, 6), "PNG colour type %d depth %d" % (ctype, depth))
    bpp = 3 if ctype == 2 else 4
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        ft = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if ft == 1:
                line[i] = (line[i] + a) & 255
            elif ft == 2:
                line[i] = (line[i] + b) & 255
            elif ft == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ft == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, bpp, rows


def test_chromium(exe, data, awk, chromium):
    if not chromium or not shutil.which(chromium):
        print("SKIPPED: chromium not found (Debian package chromium, scripts/install-deps)")
        return
    make_sets(exe, data, awk)
    report(exe, "r.html", rc=1)
    js = json.loads(read("r.json"))
    drawn = sum(p["drawn"] for c in js["cases"] for p in c["plots"])
    expect(drawn == 3, "%d plots drawn" % drawn)
    url = "file://" + os.path.abspath("r.html")
    base = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--user-data-dir=" + os.path.abspath("profile"),
            "--no-first-run", "--hide-scrollbars"]
    t0 = time.monotonic()
    dom = subprocess.run(base + ["--dump-dom", url], capture_output=True, text=True, timeout=120)
    expect(dom.returncode == 0, "chromium --dump-dom: exit %d\n%s" % (dom.returncode, dom.stderr[-2000:]))
    page = dom.stdout
    expect("<h1>tetherbench report</h1>" in page, "the rendered DOM has no title")
    svgs = re.findall(r"<svg\b.*?</svg>", page, flags=re.S)
    expect(len(svgs) == drawn, "%d svg elements in the DOM, %d plots" % (len(svgs), drawn))
    for k, s in enumerate(svgs):
        # a drawn curve: a path with at least 10 points (each plot has one per simulator with the column)
        curves = [d for d in re.findall(r"<path\b[^>]*\bd=\"([^\"]*)\"", s) if len(re.findall(r"[ML]", d)) >= 10]
        expect(curves, "svg %d has no drawn curve" % k)
    shot = os.path.abspath("shot.png")
    p = subprocess.run(base + ["--screenshot=" + shot, "--window-size=1200,3000", url], capture_output=True,
                       text=True, timeout=120)
    elapsed = time.monotonic() - t0
    expect(p.returncode == 0 and os.path.exists(shot), "chromium --screenshot: exit %d\n%s" % (p.returncode,
                                                                                            p.stderr[-2000:]))
    size = os.path.getsize(shot)
    # a blank 1200x3000 page compresses to a few kB; text, tables and plots to well over 50 kB
    expect(size > 50000, "screenshot of %d bytes" % size)
    w, h, bpp, rows = png_pixels(shot)
    expect((w, h) == (1200, 3000), "screenshot %dx%d" % (w, h))
    colours, dark = set(), 0
    for y in range(0, h, 4):
        row = rows[y]
        for x in range(0, w * bpp, 4 * bpp):
            px = row[x:x + 3]
            colours.add(px)
            dark += sum(px) < 384
    sampled = (h // 4) * (w // 4)
    # text and table rules: a few per cent of the page is dark; a blank page has none
    expect(dark > 0.005 * sampled, "%d dark pixels of %d sampled" % (dark, sampled))
    # the pass/fail cell colours, the plot lines and anti-aliased text: many colours
    expect(len(colours) > 50, "%d colours" % len(colours))
    print("chromium: DOM and screenshot in %.1f s; %d svg plots, %d bytes, %d colours" % (elapsed, len(svgs), size,
                                                                                      len(colours)))


def main():
    if len(sys.argv) < 6:
        print(__doc__)
        sys.exit(2)
    test, exe, work, data, awk = sys.argv[1:6]
    chromium = sys.argv[6] if len(sys.argv) > 6 else ""
    exe, data, awk = os.path.abspath(exe), os.path.abspath(data), os.path.abspath(awk)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    os.chdir(work)
    tests = {"basic": test_basic, "third-party": test_third_party, "no-gnuplot": test_no_gnuplot,
             "deterministic": test_deterministic}
    if test == "chromium":
        test_chromium(exe, data, awk, chromium)
    elif test in tests:
        tests[test](exe, data, awk)
    else:
        fail("unknown test " + test)


if __name__ == "__main__":
    main()
