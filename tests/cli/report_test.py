#!/usr/bin/env python3
"""Tests of `tetherbench report` (docs/reports.md) on three quick built-in
cases and two synthetic third-party result sets made at test time from the
suite's own records (tetherbench run, tests/cli/data/csv-edit.awk):

  edited/   synthetic-edited: libration-in-1km with the subsatellite's mass
            metadata edited to 501 kg (its metadata check must fail),
            modes-longitudinal-fixed as run (passes), no libration-out-tss
            record (not run), and no-such-case.csv (a file named after no
            case: noted, not checked)
  loose/    synthetic-loose: libration-in-1km from adams at rtol 1e-4, 3e-5 to 5e-5
            off the libration frequency (omega_libration must fail)

  detuned/  synthetic-detuned (test sections): libration-in-1km flown 2000 km
            up (tests/cli/data/report/detuned-1km.yaml: its libration line
            26 % slow, the spectral peak away from the predicted line) and
            wg3-massless from erk at rtol 1e-5 (its difference from the
            reference outside the tolerance band)

usage: report_test.py TEST EXE WORKDIR DATA AWK [CHROMIUM]
(DATA: tests/cli/data/report, the manifests; AWK: tests/cli/data/csv-edit.awk)
TEST: basic, third-party, no-gnuplot, deterministic, sections, chromium.
The working directory is emptied first. Exit 0: passed; a message and exit 1:
failed; "SKIPPED: ..." and exit 0 when chromium is not installed.
"""
import json
import math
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
# and the spectrum of each column a frequency check reads (no case here has a reference)
SPECTRA = PLOTS
# the report's own plots: three convergence studies, the work-precision figure
STUDY_PLOTS = 3
WP_PLOTS = 1
ALL_PLOTS = 3 + 3 + STUDY_PLOTS + WP_PLOTS
MODES_STUDY = ("modes-longitudinal-fixed", "beads", [8, 16, 32], ["--beads", "8,16,32"])
STUDIES = [("wg2-bowed-tether", "beads", [16, 23, 32, 45, 64],
            ["--beads", "16,23,32,45,64", "--t-end", "600", "--columns",
             "line.theta,line.phi,subsatellite.x,subsatellite.z"]),
           ("wg3-massless", "rtol", [1e-7, 1e-9, 1e-11, 1e-13],
            ["--rtols", "1e-7,1e-9,1e-11,1e-13", "--integrator", "bdf"])]
INTEGRATORS = ["bdf", "adams", "erk", "dirk"]
WP_RTOLS = [1e-6, 1e-8, 1e-10]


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
    run([exe, "run", "libration-in-1km", "--quiet", "--integrator", "adams", "--rtol", "1e-4", "-o",
         "loose/libration-in-1km.csv"])


def report(exe, out, sets=True, jobs=None, env=None, rc=None, cases=CASES):
    args = [exe, "report"] + cases + ["-o", out]
    if sets is True:
        args += ["--simulator", "edited", "--simulator", "loose"]
    elif sets:
        args += sets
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
        kinds = {k: [p["column"] for p in c["plots"] if p["kind"] == k] for k in ["history", "spectrum", "difference"]}
        expect(kinds == {"history": PLOTS[c["case"]], "spectrum": SPECTRA[c["case"]], "difference": []},
               "plots of %s: %s" % (c["case"], kinds))
        expect(len(c["plots"]) == 2, "no other plot kinds")
        expect(all(p["drawn"] for p in c["plots"]), "every plot drawn")
        # the suite's record's strongest line is on a predicted one (zero-padding x16: 1/32 bin)
        for sp in (p for p in c["plots"] if p["kind"] == "spectrum"):
            own = sp["simulators"][0]
            expect(own["simulator"] == "tetherbench" and abs(own["offset_bins"]) < 0.05,
                   "%s: spectral peak %s" % (c["case"], own))
            expect(own["nearest_line"] in [l["omega"] for l in sp["lines"]], "the nearest line is a predicted one")
            checks = {k["name"]: k for k in c["results"][0]["checks"]}
            for l in sp["lines"]:
                names = l["checks"].split(", ")
                expect(all(abs(checks[n]["expected"] - l["omega"]) <= 1e-6 * l["omega"] for n in names),
                       "line %s is the checks' expected value" % l)
        r = c["results"][0]
        expect(r["result"] == "pass" and r["checks"] and all(k["passed"] for k in r["checks"]), "%s passes" % c["case"])
    expect(js["gnuplot"] is True, "gnuplot found")
    expect(svg_count(html) == ALL_PLOTS, "%d svg elements, %d plots" % (svg_count(html), ALL_PLOTS))
    expect(len(js["studies"]) == STUDY_PLOTS and all(st["drawn"] for st in js["studies"]), "the studies drawn")
    expect(js["timing"]["work_precision"]["drawn"] is True, "work-precision drawn")
    # the sections
    for h in ['id="summary"', 'id="simulators"', 'id="attributes"', 'id="cases"', 'id="timing"', 'id="studies"',
              'id="study-wg2-bowed-tether-beads"', 'id="study-wg3-massless-rtol"', 'id="work-precision"',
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
    # adams at rtol 1e-4 is 3e-5 to 5e-5 off here (its last bits move that figure by a factor of 2;
    # erk at rtol 1e-3 moved from 2.2e-6 to 1.4e-7), the tolerance 1e-7: over 10 tolerances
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
    expect(svg_count(html) == ALL_PLOTS, "%d svg elements" % svg_count(html))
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
    expect(html.count("not drawn: gnuplot was not found on PATH (install gnuplot-nox)") == ALL_PLOTS,
           "a message per plot")
    expect(md.count("not drawn: gnuplot was not found on PATH") == ALL_PLOTS, "the Markdown says so too")
    expect(all(not p["drawn"] for c in js["cases"] for p in c["plots"]), "plots drawn without gnuplot")
    expect(not any(st["drawn"] for st in js["studies"]) and not js["timing"]["work_precision"]["drawn"],
           "study plots drawn without gnuplot")
    # the numbers do not need gnuplot
    spectra = [p for c in js["cases"] for p in c["plots"] if p["kind"] == "spectrum"]
    expect(len(spectra) == 3 and all(abs(p["simulators"][0]["offset_bins"]) < 0.05 for p in spectra),
           "the spectral peaks without gnuplot")
    expect(all(col["order"] is not None for st in js["studies"] for col in st.get("columns", st.get("modes"))),
           "the orders")
    expect(len(js["timing"]["work_precision"]["runs"]) == 12, "the work-precision runs")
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
        # the timing section is small (but for its work-precision plot): the rest of the report is compared
        timing = len(re.sub(r"<svg\b.*?</svg>", "", x, flags=re.S)) - len(sx)
        expect(timing < 5000, "the timing section of a.%s is %d bytes" % (ext, timing))
        # the new sections are among the compared bytes
        needles = {"html": ['<figure class="plot spectrum">', 'id="studies"', '<figure class="plot convergence">',
                            '<table class="spectrum">'],
                   "json": ['"kind":"spectrum"', '"peak_omega":', '"studies":[', '"order":'],
                   "md": ["## Convergence studies", "| simulator | strongest line (rad/s)", "| column | d(16, 23)"]}
        for n in needles[ext]:
            expect(n in sx, "%r not in the compared part of a.%s" % (n, ext))


def test_reuse(exe, data, awk):
    """--results DIR --reuse checks the records an earlier report kept
    there instead of running them again: the same report outside the timing
    section, whose case times say "reused". Negative controls: a record of
    another case under a case's name is run again (its time is a number);
    a kept record whose metadata were changed is reused, and its checks fail."""
    os.makedirs("rec")
    first = run([exe, "report"] + CASES + ["-o", "a.html", "--results", "rec", "--no-studies"], rc=0)
    again = run([exe, "report"] + CASES + ["-o", "b.html", "--results", "rec", "--reuse", "--no-studies"], rc=0)
    expect(first.stdout.replace("a.", "b.") == again.stdout, "the reused report says something else")
    for ext in ["html", "json", "md"]:
        expect(strip_timing(read("a." + ext), ext) == strip_timing(read("b." + ext), ext),
               "a.%s and b.%s differ outside the timing section" % (ext, ext))
    timing = json.loads(read("b.json"))["timing"]["cases"]
    expect(sorted(timing) == sorted(CASES) and all(v is None for v in timing.values()),
           "every case reused (no CPU time): %s" % timing)
    expect(read("b.html").count("reused (--reuse)") == len(CASES), "the timing table says reused for each case")
    expect(all(v is not None and v > 0 for v in json.loads(read("a.json"))["timing"]["cases"].values()),
           "the first report timed each run")
    # a record of another case under this case's name: run again
    shutil.copy("rec/libration-in-1km.csv", "rec/modes-longitudinal-fixed.csv")
    # a record of this case with its metadata changed (501 kg for 500): reused, and its metadata check fails
    with open("edited-1km.csv", "w") as out:
        subprocess.run(["awk", "-v", "op=set-meta", "-v", "name=body.subsatellite.mass", "-v", "value=501", "-f", awk,
                        "rec/libration-in-1km.csv"], stdout=out, check=True)
    shutil.move("edited-1km.csv", "rec/libration-in-1km.csv")
    third = run([exe, "report"] + CASES + ["-o", "c.html", "--results", "rec", "--reuse", "--no-studies"], rc=1)
    timing = json.loads(read("c.json"))["timing"]["cases"]
    expect(timing["modes-longitudinal-fixed"] is not None, "another case's record was reused: %s" % timing)
    expect(timing["libration-in-1km"] is None, "the changed record of libration-in-1km was not reused: %s" % timing)
    expect("tetherbench: 2 passed, 1 failed" in third.stdout, "the changed record fails its checks: %s" % third.stdout)
    run([exe, "report", "libration-in-1km", "-o", "d.html", "--reuse"], rc=2)


def least_squares_order(levels, d, axis):
    """-slope of log d against log N (N = beads or 1/rtol), d[i] attributed to levels[i]."""
    xs = [math.log(l if axis == "beads" else 1 / l) for l in levels[:len(d)]]
    ys = [math.log(v) for v in d]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return -sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def test_sections(exe, data, awk):
    os.makedirs("detuned")
    shutil.copy(os.path.join(data, "detuned.yaml"), "detuned/manifest.yaml")
    run([exe, "run", os.path.join(data, "detuned-1km.yaml"), "--quiet", "-o", "detuned/libration-in-1km.csv"])
    run([exe, "run", "wg3-massless", "--quiet", "--integrator", "erk", "--rtol", "1e-5", "-o",
         "detuned/wg3-massless.csv"])
    p = report(exe, "r.html", sets=["--simulator", "detuned"], cases=["libration-in-1km", "wg3-massless"], rc=1)
    expect(p.stdout == "tetherbench: 2 passed, 0 failed, 0 could not be checked, 0 not run\n"
           "synthetic-detuned: 0 passed, 2 failed, 0 could not be checked, 0 not run\n"
           "wrote r.html, r.json, r.md\n", "stdout:\n" + p.stdout)
    html, md, js = read("r.html"), read("r.md"), json.loads(read("r.json"))
    cases = {c["case"]: c for c in js["cases"]}
    checks = {c["case"]: {r["simulator"]: {k["name"]: k for k in r["checks"]} for r in c["results"]}
              for c in js["cases"]}
    # spectra: the suite's peak on the line, the detuned record's far from it (and its checks fail)
    sp = [p for p in cases["libration-in-1km"]["plots"] if p["kind"] == "spectrum"]
    expect(len(sp) == 1 and sp[0]["column"] == "line.theta" and sp[0]["drawn"], "one spectrum: %s" % sp)
    sims = {x["simulator"]: x for x in sp[0]["simulators"]}
    own, bad = sims["tetherbench"], sims["synthetic-detuned"]
    expect(abs(own["offset_bins"]) < 0.05, "own peak %s" % own)
    expect(abs(own["peak_omega"] - checks["libration-in-1km"]["tetherbench"]["omega_libration"]["expected"]) <
           0.05 * own["record_bin"], "own peak at the expected frequency")
    # 2000 km up: n and the libration (sqrt 3 n) 26 % slower, 4.4 record bins of 10 orbits at 300 km
    expect(bad["offset_bins"] < -3, "detuned peak %s" % bad)
    expect(abs(bad["peak_omega"] / own["peak_omega"] - (6678137.0 / 8378137.0) ** 1.5) < 0.01,
           "detuned peak at the 2000 km libration: %r" % (bad["peak_omega"] / own["peak_omega"]))
    expect(not checks["libration-in-1km"]["synthetic-detuned"]["omega_libration"]["passed"],
           "the detuned frequency check fails")
    # differences from the reference: one plot per reference column; the band's verdict is the check's
    diffs = [p for p in cases["wg3-massless"]["plots"] if p["kind"] == "difference"]
    ref_checks = [k for k in checks["wg3-massless"]["tetherbench"].values() if k["name"].endswith("_history")]
    expect(len(diffs) == len(ref_checks) and len(diffs) >= 3 and all(p["drawn"] for p in diffs),
           "%d difference plots for %d reference checks" % (len(diffs), len(ref_checks)))
    exceeded = 0
    for d in diffs:
        sims = {x["simulator"]: x for x in d["simulators"]}
        expect(set(sims) == {"tetherbench", "synthetic-detuned"}, "simulators of %s" % d["column"])
        for sim, x in sims.items():
            k = [k for k in checks["wg3-massless"][sim].values()
                 if k["name"].endswith("_history") and k["tolerance"] == d["tolerance"] and k["measured"] == x["max_deviation"]]
            # the plot's largest departure is the check's measured value, to the last digit
            expect(len(k) >= 1, "%s %s: max deviation %r is no check's measured" % (d["column"], sim, x["max_deviation"]))
            expect(x["within"] == k[0]["passed"], "%s %s: band and check disagree" % (d["column"], sim))
        expect(sims["tetherbench"]["within"] and sims["tetherbench"]["max_deviation"] <= d["tolerance"],
               "the suite's record within the band")
        exceeded += not sims["synthetic-detuned"]["within"]
        expect(sims["synthetic-detuned"]["max_deviation"] > 10 * sims["tetherbench"]["max_deviation"],
               "erk at 1e-5 departs more: %s" % sims)
    expect(exceeded >= 2, "the loose record exceeds %d bands" % exceeded)
    expect(html.count('<td class="fail">exceeds</td>') == exceeded, "the page's exceeding cells")
    expect(html.count('<td class="pass">within</td>') == 2 * len(diffs) - exceeded, "the page's within cells")
    expect(md.count(" | exceeds |") == exceeded, "the Markdown's exceeding rows")
    for d in diffs:
        x = [x for x in d["simulators"] if x["simulator"] == "synthetic-detuned"][0]
        row = "| synthetic-detuned | %.6g | %.6g | %s |" % (x["max_deviation"], d["tolerance"],
                                                           "within" if x["within"] else "exceeds")
        expect(row in md, "no Markdown row %r" % row)
    row = "| synthetic-detuned | %.6g | %.6g | %.6g | %.6g |" % (bad["peak_omega"], bad["nearest_line"],
                                                               bad["offset_bins"], bad["record_bin"])
    expect(row in md, "no Markdown row %r" % row)
    expect('<td class="n">%.6g</td>' % bad["offset_bins"] in html, "the page's offset")
    # convergence studies: the orders are converge --json's, to the last digit
    expect([(st["case"], st["axis"], st["levels"]) for st in js["studies"]] == [s[:3] for s in [MODES_STUDY] + STUDIES],
           "the studies %s" % [(st["case"], st["axis"]) for st in js["studies"]])
    # the frequencies' study in beads: converge --json's numbers; the continuum-fitted ones plotted, order 2 +- 0.25
    st = js["studies"][0]
    v = json.loads(run([exe, "converge", MODES_STUDY[0], "--quiet", "--json"] + MODES_STUDY[3], rc=None).stdout)
    keys = ["name", "expected_from", "per_beads", "order", "order_stderr", "extrapolated", "extrapolation_error", "passed"]
    expect([{k: m[k] for k in keys} for m in st["modes"]] == [{k: m.get(k) for k in keys} for m in v["modes"]],
           "the frequency study differs from converge --json's")
    plotted = [m for m in st["modes"] if m["plotted"]]
    expect([m["name"] for m in plotted] == ["omega1", "omega2"], "plotted modes %s" % [m["name"] for m in plotted])
    for m in plotted:
        errs = [b["error"] for b in m["per_beads"]]
        # error falls as N^-p: the order is the slope of the plotted errors (exact expected: one value for every N)
        expect(errs[0] > errs[1] > errs[2] > 0 and abs(m["order"] - 2) < 0.25, "%s: %s, order %r" % (m["name"], errs,
                                                                                                m["order"]))
        expect(abs(least_squares_order([8, 16, 32], errs, "beads") - m["order"]) < 1e-9, "slope of %s" % m["name"])
        expect("%s: order %.3f +- %.3f" % (m["name"], m["order"], m["order_stderr"]) in html, "the key of " + m["name"])
    # a bead-model check (exact at every N) is not plotted: its error is round-off
    expect(all(not m["plotted"] and m["name"].endswith("_bead_model") for m in st["modes"][2:]), "bead-model modes")
    for st, (case, axis, levels, args) in zip(js["studies"][1:], STUDIES):
        v = json.loads(run([exe, "converge", case, "--quiet", "--json"] + args, rc=None).stdout)
        got = [(c["column"], c["order"], c["order_stderr"], c["differences"], c["passed"]) for c in st["columns"]]
        want = [(c["column"], c["order"], c["order_stderr"], c["differences"], c["passed"]) for c in v["columns"]]
        expect(got == want, "%s: report %s, converge %s" % (case, got, want))
        expect(all(c["passed"] for c in st["columns"]) and len(st["columns"]) >= 3, "%s: orders as expected" % case)
        for c in st["columns"]:
            expect(abs(c["order"] - st["expected_order"]) <= st["order_tolerance"], "%s order %r" % (case, c["order"]))
            expect(c["order_stderr"] is not None and 0 < c["order_stderr"] < 0.1, "%s stderr %r" % (case, c["order_stderr"]))
            # the order is the slope of the plotted points; a point 10 % off moves it by more than 1e-9
            expect(abs(least_squares_order(levels, c["differences"], axis) - c["order"]) < 1e-9,
                   "%s %s: slope of the points" % (case, c["column"]))
            off = list(c["differences"])
            off[-1] *= 1.1
            expect(abs(least_squares_order(levels, off, axis) - c["order"]) > 1e-3, "the slope check detects a change")
            cell = '<td class="n">%.6g</td><td class="n">%.6g</td>' % (c["order"], c["order_stderr"])
            expect(cell in html, "%s %s: no order cells %s in the page" % (case, c["column"], cell))
            expect("| %.6g | %.6g |" % (c["order"], c["order_stderr"]) in md, "the Markdown's order")
            expect("%s: order %.3f +- %.3f" % (c["column"], c["order"], c["order_stderr"]) in html,
                   "the order in the plot's key")
    # work-precision: a row per integrator and rtol; bdf's error falls with rtol
    wp = js["timing"]["work_precision"]
    expect(wp["case"] == "wg3-massless" and wp["drawn"], "work-precision %s" % wp.get("message"))
    expect([(r["integrator"], r["rtol"]) for r in wp["runs"]] == [(i, t) for i in INTEGRATORS for t in WP_RTOLS],
           "runs %s" % [(r["integrator"], r["rtol"]) for r in wp["runs"]])
    err = {(r["integrator"], r["rtol"]): r["error"] for r in wp["runs"]}
    bdf = [err[("bdf", t)] for t in WP_RTOLS]
    expect(bdf[0] > bdf[1] > bdf[2] > 0, "bdf errors %s" % bdf)
    for i in INTEGRATORS:
        # tighter is more accurate: a factor 10 over 1e-6 .. 1e-10 at least (a tolerance not followed fails)
        expect(err[(i, 1e-6)] > 10 * err[(i, 1e-10)] > 0 and err[(i, 1e-6)] < 0.1, "%s errors %s" % (
            i, [err[(i, t)] for t in WP_RTOLS]))
        expect(all(r["cpu_seconds"] > 0 and r["steps"] > 0 for r in wp["runs"] if r["integrator"] == i), "CPU of " + i)
    timing = html[html.index("<!-- timing:begin -->"):html.index("<!-- timing:end -->")]
    table = timing[timing.index('<table class="work-precision">'):]
    table = table[:table.index("</table>")]
    expect(table.count("<tr><td>") == len(INTEGRATORS) * len(WP_RTOLS), "the page's work-precision rows")
    for r in wp["runs"]:
        expect('<tr><td>%s</td><td class="n">%g</td><td class="n">%.6g</td>' % (r["integrator"], r["rtol"], r["error"])
               in table, "no row for %s %g" % (r["integrator"], r["rtol"]))
        expect("| %s | %g | %.6g |" % (r["integrator"], r["rtol"], r["error"]) in md, "Markdown row %s" % r["integrator"])
    # --no-studies leaves them out and says so
    p = report(exe, "n.html", sets=False, cases=["libration-in-1km", "--no-studies"], rc=0)
    n = json.loads(read("n.json"))
    expect(n["studies"] == [] and n["timing"]["work_precision"] is None, "--no-studies ran studies")
    expect("Not run (<code>--no-studies</code>)" in read("n.html") and svg_count(read("n.html")) == 2,
           "the page without studies")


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
    expect(drawn == 6, "%d case plots drawn" % drawn)
    drawn += sum(st["drawn"] for st in js["studies"]) + js["timing"]["work_precision"]["drawn"]
    expect(drawn == ALL_PLOTS, "%d plots drawn" % drawn)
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
    figures = re.findall(r'<figure class="plot ([a-z-]+)">\s*(<svg\b.*?</svg>)?', page, flags=re.S)
    kinds = {}
    for kind, s in figures:
        kinds[kind] = kinds.get(kind, 0) + (1 if s else 0)
    # the number of plots of each kind, each drawn
    expect(kinds == {"history": 3, "spectrum": 3, "convergence": STUDY_PLOTS, "work-precision": WP_PLOTS},
           "plots per kind %s" % kinds)
    for k, (kind, s) in enumerate(figures):
        # a drawn curve: a path with at least 10 points (each plot has one per simulator with the column);
        # the studies' and work-precision's a point symbol per measurement (6, 16, 18 and 12)
        curves = [d for d in re.findall(r"<path\b[^>]*\bd=\"([^\"]*)\"", s) if len(re.findall(r"[ML]", d)) >= 10]
        points = len(re.findall(r"<use\b", s))
        expect(points >= 6 if kind in ("convergence", "work-precision") else curves,
               "svg %d (%s) has no drawn curve (%d points)" % (k, kind, points))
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
             "deterministic": test_deterministic, "sections": test_sections, "reuse": test_reuse}
    if test == "chromium":
        test_chromium(exe, data, awk, chromium)
    elif test in tests:
        tests[test](exe, data, awk)
    else:
        fail("unknown test " + test)


if __name__ == "__main__":
    main()
