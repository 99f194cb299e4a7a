#!/usr/bin/python3
"""Checks that case files read as numbers in a YAML 1.1 reader too.

tetherbench reads case files with libfyaml (YAML 1.2), which reads 1e5,
6.0e4 and the like as numbers; YAML 1.1 readers such as PyYAML read them as
text, and 010 as octal. docs/cases.md asks for numbers both read alike
(1.0e+5, 300.0e+3, 5000, .inf). This loads each file with PyYAML
(yaml.safe_load: YAML 1.1) and fails, naming the file and the path of the
value, for every value under a key where the case format expects a number
that PyYAML did not read as one: text that is a number in YAML 1.2 (anything
Python's float() accepts), or anything else that is not a number.

usage: yaml11_numbers.py CASE.yaml...      exit 0: all numbers; 1: some are not; 2: usage or unreadable file
       yaml11_numbers.py --self-test       the checker's own test
"""
import sys

import yaml

# Where the case format expects numbers: (section, key) for mappings,
# "LIST" marking a list's items. Everything else is text or structure.
NUMBER_KEYS = {
    ("gravity",): {"mu", "Re", "J2", "J3", "J4"},
    ("orbit",): {"altitude", "radius", "eccentricity", "inclination_deg", "inclination"},
    ("bodies", "LIST"): {"mass"},
    ("tether", "LIST"): {"length", "EA", "damping", "mass", "beads"},
    ("initial",): {"in_plane_deg", "in_plane", "out_of_plane_deg", "out_of_plane", "in_plane_rate",
                   "in_plane_rate_n", "out_of_plane_rate", "out_of_plane_rate_n", "stretch"},
    ("run",): {"orbits", "t_end", "dt_out", "rtol"},
    ("checks", "LIST"): {"tolerance"},
    ("checks", "LIST", "control"): {"size"},
    # a case's overrides of the data base's entries (docs/cases.md, "The data base")
    ("orbit_overrides",): {"mu", "Re", "J2", "J3", "J4", "altitude", "radius", "eccentricity", "inclination_deg",
                           "inclination"},
    ("tether_overrides",): {"mass", "beads", "damping"},
    # the data base itself (testcases/database.yaml)
    ("orbits", "LIST", "gravity"): {"mu", "Re", "J2", "J3", "J4"},
    ("orbits", "LIST", "orbit"): {"altitude", "radius", "eccentricity", "inclination_deg", "inclination"},
    ("systems", "LIST", "bodies", "LIST"): {"mass"},
    ("systems", "LIST", "tether"): {"length", "diameter", "EA", "mass", "damping"},
}
# Lists whose every item is a number.
NUMBER_LISTS = {("initial", "ring", "legendre")}


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def looks_like_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def problem(value):
    """Why value, where a number belongs, is not one for YAML 1.1; None when it is."""
    if is_number(value):
        return None
    if isinstance(value, str) and looks_like_number(value):
        return "'%s' is text to YAML 1.1 readers (a number in YAML 1.2): write it as docs/cases.md says " \
               "(1.0e+5, 300.0e+3, 5000, .inf)" % value
    return "%r is not a number" % (value,)


def walk(node, shape, path, out):
    """Appends (path, why) for every number-expecting place under node."""
    if isinstance(node, dict):
        numbers = NUMBER_KEYS.get(shape, set())
        for key, value in node.items():
            here = "%s.%s" % (path, key) if path else str(key)
            if key in numbers:
                why = problem(value)
                if why:
                    out.append((here, why))
            else:
                walk(value, shape + (str(key),), here, out)
    elif isinstance(node, list):
        for i, item in enumerate(node):
            here = "%s[%d]" % (path, i)
            if shape in NUMBER_LISTS:
                why = problem(item)
                if why:
                    out.append((here, why))
            else:
                walk(item, shape + ("LIST",), here, out)


def check_text(text):
    found = []
    walk(yaml.safe_load(text), (), "", found)
    return found


def check_file(path):
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except (OSError, UnicodeDecodeError) as e:
        print("%s: cannot be read: %s" % (path, e), file=sys.stderr)
        return None
    try:
        return check_text(text)
    except yaml.YAMLError as e:
        return [("", "not YAML 1.1: %s" % str(e).replace("\n", " "))]


def self_test():
    good = ("gravity: {mu: 3.986004418e+14, Re: 6378137.0, J2: 1.08262668e-3}\n"
            "orbit: {altitude: 300.0e+3, inclination_deg: 28.5}\n"
            "bodies: [{name: '1000', mass: .inf}, {name: b, mass: 500}]\n"
            "tether: [{name: s, length: 1000, EA: 6.0e+4, mass: 10, beads: 16}]\n"
            "initial: {in_plane_deg: 5, ring: {direction: in-plane, legendre: [0, 1.0e-3]}}\n"
            "run: {orbits: 10, dt_out: 20, rtol: 1.0e-12, integrator: bdf}\n"
            "checks: [{name: c, tolerance: 1.0e-7, expected: zero, control: {kind: mu, size: 1.0e-3}}]\n")
    assert check_text(good) == [], check_text(good)
    bad = {
        "gravity: {mu: 3.986004418e14}\n": "gravity.mu",
        "orbit: {altitude: 300e3}\n": "orbit.altitude",
        "bodies: [{name: a, mass: 1}, {name: b, mass: 1e5}]\n": "bodies[1].mass",
        "tether: [{name: s, length: 1000, EA: 6.0e4}]\n": "tether[0].EA",
        "initial: {ring: {direction: in-plane, legendre: [0, 1e-3]}}\n": "initial.ring.legendre[1]",
        "run: {rtol: 1e-12}\n": "run.rtol",
        "run: {dt_out: '20'}\n": "run.dt_out",
        "run: {orbits: yes}\n": "run.orbits",
        "checks: [{tolerance: 1e-7}]\n": "checks[0].tolerance",
        "checks: [{control: {size: 1e-3}}]\n": "checks[0].control.size",
        "orbit: {eccentricity: inf}\n": "orbit.eccentricity",
    }
    for text, where in bad.items():
        found = check_text(text)
        assert [p for p, _ in found] == [where], (text, found)
    print("yaml11_numbers.py: self-test passed")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) < 2:
        print("usage: yaml11_numbers.py CASE.yaml... | --self-test", file=sys.stderr)
        return 2
    status = 0
    for path in argv[1:]:
        found = check_file(path)
        if found is None:
            status = 2
            continue
        for where, why in found:
            print("%s: %s: %s" % (path, where or "(file)", why), file=sys.stderr)
            status = max(status, 1)
    if status == 0:
        print("yaml11_numbers.py: %d case files read as numbers in YAML 1.1" % (len(argv) - 1))
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
