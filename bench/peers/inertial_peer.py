#!/usr/bin/python3
"""inertial-peer: an independent tether simulator for tetherbench's cases.

Written from tetherbench's documentation (docs/output-format.md, docs/cases.md,
docs/user-guide.md, docs/analytic/) and the peer specification alone, as an
outside engineer would write one: it does not share code or formulation with
the suite's own simulator.

Formulation: inertial Cartesian positions and velocities of every body and
bead (planet-centred inertial frame, 6 numbers per body), point masses joined
by tension-only Kelvin-Voigt segments, zonal gravity J2..J4, integrated with
scipy.integrate.solve_ivp.  Output: tetherbench's uniform CSV.

    /usr/bin/python3 bench/peers/inertial_peer.py CASE.yaml -o OUT.csv \
        [--rtol 1e-12] [--atol-pos M] [--atol-vel MPS] \
        [--method DOP853|Radau|LSODA] [--t-end S] [--dt-out S] \
        [--initial-from CSV] [--beads N]
    /usr/bin/python3 bench/peers/inertial_peer.py --self-test

Case files may refer to the data base (testcases/database.yaml: `system:
NAME` with `tether_overrides`, `orbit: NAME` with `orbit_overrides`), start
unstretched (`initial.unstretched: true`), bowed in several directions at once
(`initial.ring` as a list of shapes) and with an impulse (`initial.impulse`),
as docs/cases.md defines them; the record carries line.bow_in, line.bow_out.

Needs numpy, scipy, PyYAML; numba is optional (compiled right-hand side).
"""

import argparse
import math
import os
import sys
import tempfile
import time

import numpy as np
import yaml
from numpy.polynomial import legendre as npleg
from scipy.integrate import solve_ivp, DOP853, Radau, LSODA

try:
    import numba
    HAVE_NUMBA = os.environ.get("PEER_NO_NUMBA", "") == ""
except ImportError:  # numba is optional
    numba = None
    HAVE_NUMBA = False

GENERATOR = "inertial-peer 1"
EARTH = {"mu": 3.986004418e14, "Re": 6378137.0,
         "J2": 1.08262668e-3, "J3": -2.53265649e-6, "J4": -1.61962159e-6}


class CaseError(Exception):
    pass


# --------------------------------------------------------------------------
# Case file
# --------------------------------------------------------------------------

def num(value, what):
    """A YAML scalar as a float.  PyYAML (YAML 1.1) reads '300e3' or '1e5' as
    strings (its float pattern needs a dot and a signed exponent), so strings
    are converted here; '.inf' is already a float."""
    if isinstance(value, bool) or value is None:
        raise CaseError(f"{what}: not a number: {value!r}")
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, str):
        s = value.strip().lower()
        if s in (".inf", "+.inf"):
            return math.inf
        try:
            return float(s)
        except ValueError:
            pass
    raise CaseError(f"{what}: not a number: {value!r}")


def pick(d, keys, what, default=None, conv=None):
    """The value of the first of `keys` present in d (at most one allowed)."""
    found = [k for k in keys if k in d and d[k] is not None]
    if len(found) > 1:
        raise CaseError(f"{what}: give one of {', '.join(found)}")
    if not found:
        return default
    k = found[0]
    v = num(d[k], f"{what}.{k}")
    return conv(k, v) if conv else v


DATABASE_KEYS_ORBIT = ("mu", "Re", "J2", "J3", "J4", "altitude", "radius", "eccentricity",
                       "inclination_deg", "inclination")
DATABASE_KEYS_TETHER = ("mass", "beads", "discretisation", "damping")


def database_path(case_path):
    """testcases/database.yaml: next to the case file, else the suite's own."""
    here = os.path.join(os.path.dirname(os.path.abspath(case_path)), "database.yaml")
    if os.path.exists(here):
        return here
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "testcases", "database.yaml")


def resolve_database(doc, path):
    """Replace `system: NAME` and `orbit: NAME` (with their overrides) by the
    data base's values, in place (docs/cases.md, "The data base"): the system
    gives bodies and one segment (massless unless tether_overrides gives
    beads; then the data base's mass, or the override's), the orbit gives
    gravity and orbit. Returns the names used, or None."""
    sysname = doc.get("system")
    orbname = doc.get("orbit") if isinstance(doc.get("orbit"), str) else None
    if doc.get("tether_overrides") is not None and sysname is None:
        raise CaseError("tether_overrides: only with system: NAME")
    if doc.get("orbit_overrides") is not None and orbname is None:
        raise CaseError("orbit_overrides: only with orbit: NAME")
    if sysname is None and orbname is None:
        return None
    dbp = database_path(path)
    with open(dbp) as f:
        db = yaml.safe_load(f)
    used = {}
    if orbname is not None:
        if doc.get("gravity") is not None:
            raise CaseError("gravity: not given with orbit: NAME (the data base gives it)")
        known = [o["name"] for o in db.get("orbits") or []]
        if orbname not in known:
            raise CaseError(f"orbit: {orbname!r} is not an orbit of the data base (known: {', '.join(known)})")
        ent = (db["orbits"])[known.index(orbname)]
        grav = dict(ent.get("gravity") or {})
        orb = dict(ent.get("orbit") or {})
        ov = doc.get("orbit_overrides") or {}
        if not isinstance(ov, dict):
            raise CaseError("orbit_overrides: a mapping")
        for k, v in ov.items():
            if k not in DATABASE_KEYS_ORBIT:
                raise CaseError(f"orbit_overrides: unknown key {k!r} ({', '.join(DATABASE_KEYS_ORBIT)})")
            if k in ("mu", "Re", "J2", "J3", "J4"):
                grav[k] = v
            else:
                # one value replaces its alternative too (altitude / radius, deg / rad)
                alt = {"altitude": "radius", "radius": "altitude",
                       "inclination_deg": "inclination", "inclination": "inclination_deg"}.get(k)
                if alt is not None:
                    orb.pop(alt, None)
                orb[k] = v
        if "altitude" in ov and "radius" in ov:
            raise CaseError("orbit_overrides: give one of altitude, radius")
        doc["gravity"] = grav
        doc["orbit"] = orb
        used["orbit"] = orbname
    if sysname is not None:
        if doc.get("bodies") is not None or doc.get("tether") is not None:
            raise CaseError("bodies:, tether: not given with system: NAME (the data base gives them)")
        known = [x["name"] for x in db.get("systems") or []]
        if sysname not in known:
            raise CaseError(f"system: {sysname!r} is not a system of the data base (known: {', '.join(known)})")
        ent = db["systems"][known.index(sysname)]
        t = ent["tether"]
        if isinstance(t, list):
            # a chain (docs/cases.md, "The data base": elevator1): massless
            # segments, one between each two bodies; no overrides
            if doc.get("tether_overrides") is not None:
                raise CaseError(f"tether_overrides: {sysname!r} is a chain of massless segments")
            doc["bodies"] = [{"name": b["name"], "mass": b["mass"]} for b in ent["bodies"]]
            doc["tether"] = [{"name": x["name"], "length": x["length"], "EA": x["EA"],
                              "damping": x.get("damping", 0)} for x in t]
            used["system"] = sysname
            return used
        seg = {"name": t["name"], "length": t["length"], "EA": t["EA"], "damping": t.get("damping", 0)}
        ov = doc.get("tether_overrides") or {}
        if not isinstance(ov, dict):
            raise CaseError("tether_overrides: a mapping")
        for k in ov:
            if k not in DATABASE_KEYS_TETHER:
                raise CaseError(f"tether_overrides: unknown key {k!r} ({', '.join(DATABASE_KEYS_TETHER)})")
        if "damping" in ov:
            seg["damping"] = ov["damping"]
        if "beads" in ov:
            seg["beads"] = ov["beads"]
            seg["mass"] = ov["mass"] if "mass" in ov else t["mass"]
            if num(seg["mass"], "tether_overrides.mass") <= 0:
                raise CaseError("tether_overrides.mass: must be positive with beads")
        elif "mass" in ov:
            seg["mass"] = ov["mass"]   # a massive segment without beads: refused below, as in a segment
        if "discretisation" in ov:
            seg["discretisation"] = ov["discretisation"]
        doc["bodies"] = [{"name": b["name"], "mass": b["mass"]} for b in ent["bodies"]]
        doc["tether"] = [seg]
        used["system"] = sysname
    return used


class CrawlLaw:
    """The crawl laws of docs/analytic/elevator-control-laws.md: dl(t) and
    dl'(t) in closed form. RE is its formula for every t (it is not 0 at
    t <= 0); MHT and MIMCL are 0 before t = 0 and D after their end."""

    def __init__(self, cr):
        self.law = str(cr.get("law", ""))
        if self.law not in ("re", "mht", "mimcl"):
            raise CaseError(f"crawl.law: re, mht or mimcl, not {self.law!r}")
        self.D = num(cr.get("distance"), "crawl.distance")
        self.T1 = num(cr.get("alpha_inv"), "crawl.alpha_inv")
        self.gamma = num(cr.get("gamma"), "crawl.gamma")
        if not (self.D > 0 and self.T1 > 0 and self.gamma > 0):
            raise CaseError("crawl: distance, alpha_inv, gamma must be positive")
        if self.law == "re":
            if cr.get("chi") is not None:
                raise CaseError("crawl.chi: not a key of the RE law")
            self.Dt = num(cr.get("delay", 0.0), "crawl.delay")
            return
        if cr.get("delay") is not None:
            raise CaseError(f"crawl.delay: not a key of the {self.law.upper()} law")
        k = self.gamma
        if k < 0.5:
            raise CaseError("crawl.gamma: at least 0.5 for MHT and MIMCL")
        chi = num(cr.get("chi"), "crawl.chi")
        if not (0 < chi <= 1):
            raise CaseError("crawl.chi: in (0, 1]")
        sech2 = 1.0 / math.cosh(k)**2
        self.N = math.tanh(k) - k * sech2
        self.sech2 = sech2
        H = (math.log(math.cosh(k)) / k - k * sech2 / 2) / self.N
        self.T3 = 2 * self.T1 if self.law == "mht" else self.T1
        self.V = chi * self.D / ((self.T1 + self.T3) * H)
        self.T2 = (1 - chi) * self.D / self.V
        self.t_end = self.T1 + self.T2 + self.T3
        self.H = H

    def _h(self, x):
        k = self.gamma
        return (math.tanh(k * x) - k * x * self.sech2) / self.N

    def _G(self, x):
        k = self.gamma
        return (math.log(math.cosh(k * x)) / k - k * x * x * self.sech2 / 2) / self.N

    def eval(self, t):
        """(dl, dl') at the law's time t."""
        if self.law == "re":
            a = 1.0 / self.T1
            s = 1.0 / (1.0 + math.exp(a * (self.Dt - t)))
            c = 1.0 / (1.0 + math.exp(a * (t - self.Dt)))
            sg = s**self.gamma
            return self.D * sg, self.D * a * self.gamma * sg * c
        V, T1, T2, T3 = self.V, self.T1, self.T2, self.T3
        if t <= 0.0:
            return 0.0, 0.0
        if t <= T1:
            return V * T1 * self._G(t / T1), V * self._h(t / T1)
        if t <= T1 + T2:
            return V * T1 * self.H + V * (t - T1), V
        if t < self.t_end:
            x = (self.t_end - t) / T3
            return self.D - V * T3 * self._G(x), V * self._h(x)
        return self.D, 0.0


class Case:
    """The physical situation of a case file, plus the chain of point masses
    and pieces it turns into."""

    def __init__(self, path, beads_override=None):
        with open(path) as f:
            doc = yaml.safe_load(f)
        if not isinstance(doc, dict):
            raise CaseError(f"{path}: not a YAML mapping")
        self.id = str(doc.get("id") or os.path.splitext(os.path.basename(path))[0])
        self.database = resolve_database(doc, path)

        # gravity
        g = doc.get("gravity") or {}
        self.mu = num(g.get("mu", EARTH["mu"]), "gravity.mu")
        self.Re = num(g.get("Re", EARTH["Re"]), "gravity.Re")
        J = {"J2": 0.0, "J3": 0.0, "J4": 0.0}
        for name in g.get("zonal") or []:
            name = str(name)
            if name not in J:
                raise CaseError(f"gravity.zonal: unknown term {name!r} (J2, J3, J4)")
            J[name] = EARTH[name]
        for name in J:
            if name in g:
                J[name] = num(g[name], f"gravity.{name}")
        self.J2, self.J3, self.J4 = J["J2"], J["J3"], J["J4"]

        # orbit
        o = doc.get("orbit") or {}
        alt = pick(o, ["altitude"], "orbit")
        rad = pick(o, ["radius"], "orbit")
        if (alt is None) == (rad is None):
            raise CaseError("orbit: give one of altitude, radius")
        self.R = rad if rad is not None else self.Re + alt
        self.ecc = pick(o, ["eccentricity"], "orbit", 0.0)
        self.incl = pick(o, ["inclination_deg", "inclination"], "orbit", 0.0,
                         lambda k, v: math.radians(v) if k.endswith("_deg") else v)

        # initial attitude
        ini = doc.get("initial") or {}
        deg = lambda k, v: math.radians(v) if k.endswith("_deg") else v
        self.n0 = math.sqrt(self.mu / self.R**3)
        rate = lambda k, v: v * self.n0 if k.endswith("_n") else v
        self.theta = pick(ini, ["in_plane_deg", "in_plane"], "initial", 0.0, deg)
        self.phi = pick(ini, ["out_of_plane_deg", "out_of_plane"], "initial", 0.0, deg)
        self.thetadot = pick(ini, ["in_plane_rate", "in_plane_rate_n"], "initial", 0.0, rate)
        self.phidot = pick(ini, ["out_of_plane_rate", "out_of_plane_rate_n"], "initial", 0.0, rate)
        self.stretch = num(ini.get("stretch", 0.0), "initial.stretch")
        self.unstretched = bool(ini.get("unstretched", False))
        if self.unstretched and ini.get("stretch") is not None:
            raise CaseError("initial: unstretched: true is not given with stretch")
        ring = ini.get("ring")
        # the ring: a shape, or a list of shapes one per direction (docs/cases.md, step 4)
        self.rings = []
        shapes = ring if isinstance(ring, list) else ([ring] if ring else [])
        for k, sh in enumerate(shapes):
            what = "initial.ring" + (f"[{k}]" if isinstance(ring, list) else "")
            if not isinstance(sh, dict):
                raise CaseError(f"{what}: a mapping {{direction, legendre}}")
            dirn = str(sh.get("direction", "longitudinal"))
            if dirn not in ("longitudinal", "in-plane", "out-of-plane"):
                raise CaseError(f"{what}.direction: {dirn!r}")
            if any(d == dirn for d, _ in self.rings):
                raise CaseError(f"{what}.direction: {dirn!r} given twice (one shape per direction)")
            coef = [num(c, f"{what}.legendre") for c in sh.get("legendre") or []]
            if coef:
                self.rings.append((dirn, coef))
        imp = ini.get("impulse")
        self.impulse = None
        if imp is not None:
            if not isinstance(imp, dict) or "body" not in imp or "dv" not in imp:
                raise CaseError("initial.impulse: {body: NAME, dv: [radial, along-track, normal]}")
            dv = imp["dv"]
            if not isinstance(dv, list) or len(dv) != 3:
                raise CaseError("initial.impulse.dv: three numbers (m/s: radial, along-track, orbit normal)")
            self.impulse = (str(imp["body"]), np.array([num(c, "initial.impulse.dv") for c in dv]))

        # the environment (docs/environment.md: drag, the thermal model) is
        # not modelled here: refuse the case rather than simulate another one
        if doc.get("environment") is not None or any(isinstance(b, dict) and "drag" in b
                                                       for b in doc.get("bodies") or []):
            raise CaseError("environment:, drag: not supported by this peer (docs/environment.md)")

        # run
        run = doc.get("run") or {}
        a = self.R / (1.0 - self.ecc)
        self.period = 2.0 * math.pi * math.sqrt(a**3 / self.mu)
        orbits = pick(run, ["orbits"], "run")
        t_end = pick(run, ["t_end"], "run")
        if orbits is not None and t_end is not None:
            raise CaseError("run: give one of orbits, t_end")
        self.t_end = t_end if t_end is not None else (orbits if orbits is not None else 1.0) * self.period
        self.dt_out = pick(run, ["dt_out"], "run", 10.0)
        self.case_rtol = pick(run, ["rtol"], "run", 1e-10)

        self._build_chain(doc.get("bodies") or [], doc.get("tether") or [], beads_override)
        if doc.get("crawl") is not None:
            self._build_crawl(doc["crawl"])
        if self.impulse is not None and self.impulse[0] not in self.names:
            raise CaseError(f"initial.impulse.body: {self.impulse[0]!r} is not a body of the chain")
        if self.impulse is not None and self.inf[self.names.index(self.impulse[0])]:
            raise CaseError("initial.impulse.body: not the body of infinite mass")

    def _build_chain(self, bodies, tether, beads_override):
        names, masses = [], []
        pieces = []  # (name, l0, EA, c)
        dampers = {}  # segment name: (kd, cd)
        if not bodies:
            if len(tether) != 1 or tether[0].get("mass") is None:
                raise CaseError("bodies: []: needs exactly one massive tether segment (a free tether)")
        elif len(tether) != len(bodies) - 1:
            raise CaseError(f"tether: {len(bodies)} bodies need {len(bodies) - 1} segments, got {len(tether)}")
        for b in bodies:
            names.append(str(b["name"]))
            masses.append(num(b["mass"], f"bodies.{b['name']}.mass"))
        ninf = sum(1 for m in masses if math.isinf(m))
        if ninf > 1 or (ninf == 1 and not (math.isinf(masses[0]) or math.isinf(masses[-1]))):
            raise CaseError("bodies: at most one infinite mass, at an end of the chain")
        if any(m <= 0 or math.isnan(m) for m in masses):
            raise CaseError("bodies: masses must be positive")

        def segment(s):
            name = str(s["name"])
            L = num(s["length"], f"tether.{name}.length")
            EA = num(s["EA"], f"tether.{name}.EA")
            c = num(s.get("damping", 0.0), f"tether.{name}.damping")
            mt = num(s["mass"], f"tether.{name}.mass") if s.get("mass") is not None else 0.0
            N = None
            disc = str(s.get("discretisation", "node"))
            if mt > 0:
                if beads_override is not None:
                    N = int(beads_override)
                elif s.get("beads") is not None:
                    N = int(num(s["beads"], f"tether.{name}.beads"))
                else:
                    raise CaseError(f"tether.{name}: a massive segment needs beads")
                if disc not in ("node", "cell"):
                    raise CaseError(f"tether.{name}.discretisation: node or cell, not {disc!r}")
                if N < 1:
                    raise CaseError(f"tether.{name}.beads: at least 1")
            dmp = s.get("damper")
            if dmp is not None:
                if mt > 0:
                    raise CaseError(f"tether.{name}.damper: only on a massless segment")
                if not isinstance(dmp, dict) or "stiffness" not in dmp or "dashpot" not in dmp:
                    raise CaseError(f"tether.{name}.damper: {{stiffness: N/m, dashpot: N s/m}}")
                arr = str(dmp.get("arrangement", "parallel"))
                if arr not in ("parallel", "series"):
                    raise CaseError(f"tether.{name}.damper.arrangement: parallel or series, not {arr!r}")
                if arr == "series" and c != 0.0:
                    # the tether's strain rate would contain z': T and z' implicit in each other
                    raise CaseError(f"tether.{name}.damper.arrangement: series: not modelled with the "
                                    "segment's Kelvin-Voigt damping (give damping 0)")
                kd = num(dmp["stiffness"], f"tether.{name}.damper.stiffness")
                cd = num(dmp["dashpot"], f"tether.{name}.damper.dashpot")
                if not (kd > 0 and cd > 0):
                    raise CaseError(f"tether.{name}.damper: stiffness and dashpot must be positive")
                dampers[name] = (kd, cd, arr == "series")
            return name, L, EA, c, mt, N, disc

        if not bodies:  # free tether
            name, L, EA, c, mt, N, disc = segment(tether[0])
            if N < 2:
                raise CaseError(f"tether.{name}.beads: a free tether needs at least 2")
            if disc == "node":
                mp = mt / (N - 1)
                bm = [mp / 2] + [mp] * (N - 2) + [mp / 2]
                pl = [L / (N - 1)] * (N - 1)
            else:
                bm = [mt / N] * N
                pl = [L / N] * (N - 1)
            names = [f"{name}.b{k + 1}" for k in range(N)]
            masses = bm
            pieces = [(f"{name}.s{k + 1}", pl[k], EA, c) for k in range(N - 1)]
        else:
            out_n, out_m = [names[0]], [masses[0]]
            for k, s in enumerate(tether):
                name, L, EA, c, mt, N, disc = segment(s)
                if N is None:
                    pieces.append((name, L, EA, c))
                else:
                    if disc == "node":
                        bm = [mt / (N + 1)] * N
                        pl = [L / (N + 1)] * (N + 1)
                        out_m[-1] += mt / (2 * (N + 1))
                        lump_upper = mt / (2 * (N + 1))
                    else:
                        bm = [mt / N] * N
                        pl = [L / (2 * N)] + [L / N] * (N - 1) + [L / (2 * N)]
                        lump_upper = 0.0
                    for j in range(N):
                        out_n.append(f"{name}.b{j + 1}")
                        out_m.append(bm[j])
                    pieces.extend((f"{name}.s{j + 1}", pl[j], EA, c) for j in range(N + 1))
                out_n.append(names[k + 1])
                out_m.append(masses[k + 1] + (lump_upper if N is not None else 0.0))
            names, masses = out_n, out_m

        self.names = names
        self.mass = np.array(masses, dtype=float)
        self.inf = np.isinf(self.mass)
        self.iinf = int(np.flatnonzero(self.inf)[0]) if self.inf.any() else None
        self.piece_names = [p[0] for p in pieces]
        self.l0 = np.array([p[1] for p in pieces], dtype=float)
        self.EA = np.array([p[2] for p in pieces], dtype=float)
        self.damp = np.array([p[3] for p in pieces], dtype=float)
        # longitudinal dampers: one state z per damped segment, after the bodies
        self.kd = np.array([dampers.get(p[0], (0.0, 0.0))[0] for p in pieces])
        self.cd = np.array([dampers.get(p[0], (0.0, 1.0))[1] for p in pieces])
        self.damped = [k for k, p in enumerate(pieces) if p[0] in dampers]
        # 1: the damper is the seed report's unit in series with the tether
        # (docs/analytic/longitudinal-damper.md, "The damper in series")
        self.series = np.array([1 if dampers.get(p[0], (0.0, 1.0, False))[2] else 0 for p in pieces],
                               dtype=np.int64)
        # the equilibrium tension of every piece (initial_state): a series
        # unit starts at its static deformation T/kd
        self.eq_tension = np.zeros(len(pieces))
        self.zidx = np.full(len(pieces), -1, dtype=np.int64)
        self.l0_base = self.l0.copy()
        self.crawl = None
        self.crawl_coef = np.zeros(len(pieces))
        if len(names) < 2:
            raise CaseError("the chain needs at least two bodies")
        if len(set(names)) != len(names) or len(set(self.piece_names)) != len(self.piece_names):
            raise CaseError("body, bead or segment names are not unique")
        # inverse masses for the tether forces; an infinite body feels gravity only
        self.invm = np.where(self.inf, 0.0, 1.0 / np.where(self.inf, 1.0, self.mass))

    def _build_crawl(self, cr):
        """`crawl:` (docs/cases.md, "Crawl"): the law, and the coefficient of
        dl(t - start) in each segment's unstretched length."""
        if not isinstance(cr, dict):
            raise CaseError("crawl: a mapping")
        known = ("law", "distance", "alpha_inv", "gamma", "delay", "chi", "tau", "start",
                 "lengthens", "shortens", "balances")
        for k in cr:
            if k not in known:
                raise CaseError(f"crawl: unknown key {k!r}")
        self.crawl = CrawlLaw(cr)
        self.crawl_start = num(cr.get("start", 0.0), "crawl.start")
        segs = {}
        for role, sign in (("lengthens", 1.0), ("shortens", -1.0)):
            if cr.get(role) is not None:
                nm = str(cr[role])
                if nm not in self.piece_names or any(n.startswith(nm + ".") for n in self.piece_names):
                    raise CaseError(f"crawl.{role}: {nm!r} is not a massless segment")
                segs[role] = self.piece_names.index(nm)
                self.crawl_coef[segs[role]] = sign
        if not segs:
            raise CaseError("crawl: needs lengthens or shortens")
        if "shortens" in segs and self.l0_base[segs["shortens"]] <= self.crawl.D:
            raise CaseError("crawl.shortens: must be longer than distance")
        self.crawler = None
        if len(segs) == 2:
            a, b = sorted(segs.values())
            if b != a + 1:
                raise CaseError("crawl: lengthens and shortens must meet at one body")
            self.crawler = a + 1  # body index: segment k joins bodies k and k + 1
        if cr.get("balances") is not None:
            if self.crawler is None:
                raise CaseError("crawl.balances: only with both lengthens and shortens")
            nm = str(cr["balances"])
            if nm not in self.piece_names:
                raise CaseError(f"crawl.balances: {nm!r} is not a massless segment")
            k = self.piece_names.index(nm)
            if k >= self.crawler:
                raise CaseError("crawl.balances: a segment below the crawler")
            # f = m_crawler / (m_0 + .. m_k): the masses below segment k
            self.crawl_coef[k] = self.mass[self.crawler] / np.sum(self.mass[:k + 1])
        self.crawl_segs = [k for k in range(len(self.piece_names)) if self.crawl_coef[k] != 0.0]
        # the initial state is the relative equilibrium with l0(0)
        self.l0 = self.l0_at(0.0)[0]

    def l0_at(self, t):
        """Unstretched lengths and their rates at time t."""
        if self.crawl is None:
            return self.l0, np.zeros_like(self.l0)
        dl, dlr = self.crawl.eval(t - self.crawl_start)
        return self.l0_base + self.crawl_coef * dl, self.crawl_coef * dlr

    def ref_mean(self, q):
        """Mass-weighted mean over the finite bodies, or the infinite body's value."""
        if self.iinf is not None:
            return q[self.iinf]
        w = self.mass
        return np.tensordot(w, q, axes=(0, 0)) / w.sum()


# --------------------------------------------------------------------------
# Gravity: U = -mu/r [1 - sum_n J_n (Re/r)^n P_n(z/r)], n = 2, 3, 4
# --------------------------------------------------------------------------

def zonal_potential(r, mu, Re, J2, J3, J4):
    """The zonal part of U: mu/r sum_n J_n (Re/r)^n P_n(sin(latitude))."""
    r = np.asarray(r, dtype=float)
    rr = np.sqrt(np.sum(r * r, axis=-1))
    s = r[..., 2] / rr
    q = Re / rr
    P2 = 0.5 * (3 * s * s - 1)
    P3 = 0.5 * (5 * s**3 - 3 * s)
    P4 = 0.125 * (35 * s**4 - 30 * s * s + 3)
    return mu / rr * (J2 * q**2 * P2 + J3 * q**3 * P3 + J4 * q**4 * P4)


def potential(r, mu, Re, J2, J3, J4):
    rr = np.sqrt(np.sum(np.asarray(r, dtype=float)**2, axis=-1))
    return -mu / rr + zonal_potential(r, mu, Re, J2, J3, J4)


def accel_np(r, mu, Re, J2, J3, J4):
    """-grad U, closed form: with r^ = r/|r|, s = z/r, q_n = mu J_n Re^n / r^(n+2),
    a = (-mu/r^2 + sum q_n [(n+1) P_n + s P_n']) r^ - (sum q_n P_n') z^."""
    r = np.asarray(r, dtype=float)
    r2 = np.sum(r * r, axis=-1)
    rr = np.sqrt(r2)
    s = r[..., 2] / rr
    s2 = s * s
    k = Re / rr
    q2 = mu * J2 * k**2 / r2
    q3 = mu * J3 * k**3 / r2
    q4 = mu * J4 * k**4 / r2
    P2, dP2 = 0.5 * (3 * s2 - 1), 3 * s
    P3, dP3 = 0.5 * (5 * s2 - 3) * s, 0.5 * (15 * s2 - 3)
    P4, dP4 = 0.125 * ((35 * s2 - 30) * s2 + 3), 0.5 * (35 * s2 - 15) * s
    arad = (-mu / r2 + q2 * (3 * P2 + s * dP2) + q3 * (4 * P3 + s * dP3)
            + q4 * (5 * P4 + s * dP4))
    az = -(q2 * dP2 + q3 * dP3 + q4 * dP4)
    a = (arad / rr)[..., None] * r
    a[..., 2] += az
    return a


def _zonal_accel(x, yy, z, mu, Re, J2, J3, J4):
    """The zonal part of -grad U at (x, y, z): (ax, ay, az)."""
    r2 = x * x + yy * yy + z * z
    rr = math.sqrt(r2)
    s = z / rr
    s2 = s * s
    k = Re / rr
    k2 = k * k
    q2 = mu * J2 * k2 / r2
    q3 = mu * J3 * k2 * k / r2
    q4 = mu * J4 * k2 * k2 / r2
    P2 = 0.5 * (3 * s2 - 1)
    dP2 = 3 * s
    P3 = 0.5 * (5 * s2 - 3) * s
    dP3 = 0.5 * (15 * s2 - 3)
    P4 = 0.125 * ((35 * s2 - 30) * s2 + 3)
    dP4 = 0.5 * (35 * s2 - 15) * s
    arad = (q2 * (3 * P2 + s * dP2) + q3 * (4 * P3 + s * dP3) + q4 * (5 * P4 + s * dP4)) / rr
    az = -(q2 * dP2 + q3 * dP3 + q4 * dP4)
    return arad * x, arad * yy, arad * z + az


def _add_tensions(y, dy, base, invm, l0, l0dot, EA, damp, kd, cd, zidx, ser):
    """Add each taut segment's tension to the accelerations of the bodies it
    joins. Body i's position is y[base+6i : base+6i+3], its velocity the next
    three; segment k joins bodies k and k+1 (tension-only, Kelvin-Voigt).
    l0, l0dot: the unstretched lengths now and their rates (a crawl,
    docs/cases.md "Crawl": e = (l - l0)/l0, e' = (l' l0 - l l0')/l0^2).
    A segment with zidx[k] >= 0 carries a longitudinal damper (spring kd in
    series with dashpot cd, its elongation z = y[zidx[k]]): F = kd (l - l0 - z)
    adds to the tension, z' = F/cd also while slack
    (docs/analytic/longitudinal-damper.md). With ser[kk] = 1 the damper is
    instead a unit (spring kd beside dashpot cd) in line with the tether, z
    its deformation: the tether's own stretch is l - l0 - z,
    T = max(0, EA (l - l0 - z)/l0) and cd z' = T - kd z (no Kelvin-Voigt
    term: refused with a series unit)."""
    for kk in range(invm.shape[0] - 1):
        i = base + 6 * kk
        j = i + 6
        dx = y[j] - y[i]
        dyy = y[j + 1] - y[i + 1]
        dz = y[j + 2] - y[i + 2]
        l = math.sqrt(dx * dx + dyy * dyy + dz * dz)
        L0 = l0[kk]
        F = 0.0
        zk = zidx[kk]
        if zk >= 0 and ser[kk] != 0:
            zu = y[zk]
            T = EA[kk] * (l - L0 - zu) / L0
            if T < 0.0:
                T = 0.0              # slack: the unit relaxes, cd z' = -kd z
            dy[zk] = (T - kd[kk] * zu) / cd[kk]
            if T > 0:
                fi = T * invm[kk] / l
                fj = T * invm[kk + 1] / l
                dy[i + 3] += fi * dx
                dy[i + 4] += fi * dyy
                dy[i + 5] += fi * dz
                dy[j + 3] -= fj * dx
                dy[j + 4] -= fj * dyy
                dy[j + 5] -= fj * dz
            continue
        if zk >= 0:
            F = kd[kk] * (l - L0 - y[zk])
            dy[zk] = F / cd[kk]
        if l > L0:
            ux, uy, uz = dx / l, dyy / l, dz / l
            ldot = (ux * (y[j + 3] - y[i + 3]) + uy * (y[j + 4] - y[i + 4])
                    + uz * (y[j + 5] - y[i + 5]))
            rate = (ldot * L0 - l * l0dot[kk]) / (L0 * L0)
            T = EA[kk] * (l - L0) / L0 + damp[kk] * rate + F
            if T > 0:
                fi = T * invm[kk]
                fj = T * invm[kk + 1]
                dy[i + 3] += fi * ux
                dy[i + 4] += fi * uy
                dy[i + 5] += fi * uz
                dy[j + 3] -= fj * ux
                dy[j + 4] -= fj * uy
                dy[j + 5] -= fj * uz


def _rhs_loops(y, dy, invm, l0, l0dot, EA, damp, kd, cd, zidx, ser, mu, Re, J2, J3, J4):
    """Right-hand side, explicit loops (compiled by numba when available).
    State layout: body i at y[6i:6i+3] (position), y[6i+3:6i+6] (velocity);
    piece k joins bodies k and k+1."""
    nb = invm.shape[0]
    for i in range(nb):
        b = 6 * i
        x, yy, z = y[b], y[b + 1], y[b + 2]
        r2 = x * x + yy * yy + z * z
        g = -mu / (r2 * math.sqrt(r2))
        zx, zy, zz = _zonal_accel(x, yy, z, mu, Re, J2, J3, J4)
        dy[b] = y[b + 3]
        dy[b + 1] = y[b + 4]
        dy[b + 2] = y[b + 5]
        dy[b + 3] = g * x + zx
        dy[b + 4] = g * yy + zy
        dy[b + 5] = g * z + zz
    _add_tensions(y, dy, 0, invm, l0, l0dot, EA, damp, kd, cd, zidx, ser)
    return dy


def _rhs_numpy(y, invm, l0, l0dot, EA, damp, kd, cd, zidx, ser, mu, Re, J2, J3, J4):
    """The same right-hand side, vectorised with numpy (no numba)."""
    nb = invm.shape[0]
    st = y[:6 * nb].reshape(-1, 6)
    r, v = st[:, :3], st[:, 3:]
    acc = accel_np(r, mu, Re, J2, J3, J4)
    d = r[1:] - r[:-1]
    l = np.sqrt(np.sum(d * d, axis=1))
    u = d / l[:, None]
    rate = (np.sum(u * (v[1:] - v[:-1]), axis=1) * l0 - l * l0dot) / (l0 * l0)
    has = zidx >= 0
    zv = np.where(has, y[np.where(has, zidx, 0)], 0.0)
    par = has & (ser == 0)
    F = np.where(par, kd * (l - l0 - zv), 0.0)
    T = EA * (l - l0) / l0 + damp * rate + F
    T = np.where((l > l0) & (T > 0), T, 0.0)
    # a series unit: the tether's own stretch l - l0 - z carries the tension
    Ts = np.maximum(EA * (l - l0 - zv) / l0, 0.0)
    T = np.where(ser != 0, Ts, T)
    Fv = T[:, None] * u
    acc[:-1] += Fv * invm[:-1, None]
    acc[1:] -= Fv * invm[1:, None]
    out = np.concatenate((np.concatenate((v, acc), axis=1).ravel(), np.zeros(y.size - 6 * nb)))
    zdot = np.where(ser != 0, (Ts - kd * zv) / cd, F / cd)
    out[zidx[has]] = zdot[has]
    return out


def _rhs_rel_loops(y, dy, mass, invm, iinf, l0, l0dot, EA, damp, kd, cd, zidx, ser, mu, Re, J2, J3, J4):
    """Right-hand side of the relative formulation: y[0:6] the CM's inertial
    position and velocity (or the infinite body's), then per body its offset
    from it and that offset's rate. The tidal difference g(R + d) - g(R) is
    formed Encke's way for the point mass (no 9 m/s^2 terms cancel) and by
    direct differencing for the zonal terms (~1e-3 of it)."""
    nb = invm.shape[0]
    Rx, Ry, Rz = y[0], y[1], y[2]
    R2 = Rx * Rx + Ry * Ry + Rz * Rz
    Rn = math.sqrt(R2)
    R3 = R2 * Rn
    zx0, zy0, zz0 = _zonal_accel(Rx, Ry, Rz, mu, Re, J2, J3, J4)
    # the CM's own gravity
    dy[0], dy[1], dy[2] = y[3], y[4], y[5]
    dy[3] = -mu * Rx / R3 + zx0
    dy[4] = -mu * Ry / R3 + zy0
    dy[5] = -mu * Rz / R3 + zz0
    Fx = Fy = Fz = 0.0
    M = 0.0
    for i in range(nb):
        b = 6 + 6 * i
        dx, dyy, dz = y[b], y[b + 1], y[b + 2]
        rx, ry, rz = Rx + dx, Ry + dyy, Rz + dz
        r2 = rx * rx + ry * ry + rz * rz
        rn = math.sqrt(r2)
        Rd = Rx * dx + Ry * dyy + Rz * dz
        dd = dx * dx + dyy * dyy + dz * dz
        dR2 = -(2.0 * Rd + dd)
        dR3 = dR2 * (R2 + Rn * rn + r2) / (Rn + rn)
        r3 = r2 * rn
        zx1, zy1, zz1 = _zonal_accel(rx, ry, rz, mu, Re, J2, J3, J4)
        ax = -mu * (dx / r3 + Rx * dR3 / (R3 * r3)) + zx1 - zx0
        ay = -mu * (dyy / r3 + Ry * dR3 / (R3 * r3)) + zy1 - zy0
        az = -mu * (dz / r3 + Rz * dR3 / (R3 * r3)) + zz1 - zz0
        dy[b], dy[b + 1], dy[b + 2] = y[b + 3], y[b + 4], y[b + 5]
        dy[b + 3], dy[b + 4], dy[b + 5] = ax, ay, az
        if iinf < 0:
            Fx += mass[i] * ax
            Fy += mass[i] * ay
            Fz += mass[i] * az
            M += mass[i]
    if iinf < 0:
        # the tidal force moves the CM; the offsets feel it less
        for i in range(nb):
            b = 6 + 6 * i
            dy[b + 3] -= Fx / M
            dy[b + 4] -= Fy / M
            dy[b + 5] -= Fz / M
        dy[3] += Fx / M
        dy[4] += Fy / M
        dy[5] += Fz / M
    else:
        # the reference is the infinite body: it stays at offset zero
        b = 6 + 6 * iinf
        for q in range(6):
            dy[b + q] = 0.0
    _add_tensions(y, dy, 6, invm, l0, l0dot, EA, damp, kd, cd, zidx, ser)
    return dy


_rhs_jit = numba.njit(cache=False, fastmath=False)(_rhs_loops) if HAVE_NUMBA else None
_rhs_rel_jit = None
if HAVE_NUMBA:
    _zonal_accel = numba.njit(cache=False, fastmath=False)(_zonal_accel)
    _add_tensions = numba.njit(cache=False, fastmath=False)(_add_tensions)
    _rhs_rel_jit = numba.njit(cache=False, fastmath=False)(_rhs_rel_loops)


def zindex(case, base):
    """State index of each segment's damper elongation (-1: none): after
    the `base` numbers of the bodies, in segment order."""
    z = np.full(len(case.piece_names), -1, dtype=np.int64)
    for j, k in enumerate(case.damped):
        z[k] = base + j
    return z


def seg_args(case, zidx):
    """A function of t giving the segment arguments of the kernels
    (l0, l0dot, EA, damp, kd, cd, zidx, ser) at t: constant without a crawl."""
    if case.crawl is None:
        fixed = (case.l0, np.zeros_like(case.l0), case.EA, case.damp, case.kd, case.cd, zidx, case.series)
        return lambda t: fixed
    def at(t):
        l0, l0d = case.l0_at(t)
        return (l0, l0d, case.EA, case.damp, case.kd, case.cd, zidx, case.series)
    return at


def make_rhs(case, y0, use_numba=HAVE_NUMBA):
    segs = seg_args(case, zindex(case, 6 * len(case.names)))
    grav = (case.mu, case.Re, case.J2, case.J3, case.J4)
    counter = {"n": 0}
    if use_numba:
        def fun(t, y):
            counter["n"] += 1
            return _rhs_jit(y, np.empty_like(y), case.invm, *segs(t), *grav)
        fun(0.0, y0)  # compile now, not inside the timed run
        counter["n"] = 0
    else:
        def fun(t, y):
            counter["n"] += 1
            return _rhs_numpy(y, case.invm, *segs(t), *grav)
    return fun, counter


def tensions(case, r, v, t=None, z=None):
    """Tension and stretched length of every piece, and the dampers' forces
    (nt, npieces; 0 where none); r, v: (nt, nb, 3), t: (nt,), z: (nt, nd)."""
    d = r[..., 1:, :] - r[..., :-1, :]
    l = np.sqrt(np.sum(d * d, axis=-1))
    u = d / l[..., None]
    if t is None or case.crawl is None:
        l0 = np.broadcast_to(case.l0, l.shape)
        l0d = np.zeros_like(l)
    else:
        l0 = np.array([case.l0_at(tt)[0] for tt in t])
        l0d = np.array([case.l0_at(tt)[1] for tt in t])
    rate = (np.sum(u * (v[..., 1:, :] - v[..., :-1, :]), axis=-1) * l0 - l * l0d) / (l0 * l0)
    F = np.zeros_like(l)
    for j, k in enumerate(case.damped):
        if not case.series[k]:
            F[..., k] = case.kd[k] * (l[..., k] - l0[..., k] - z[..., j])
    T = case.EA * (l - l0) / l0 + case.damp * rate + F
    T = np.where((l > l0) & (T > 0), T, 0.0)
    for j, k in enumerate(case.damped):
        if case.series[k]:
            # the unit in series: the tether's own stretch l - l0 - z; the
            # record's damper force is the unit's spring's, kd z
            T[..., k] = np.maximum(case.EA[k] * (l[..., k] - l0[..., k] - z[..., j]) / l0[..., k], 0.0)
            F[..., k] = case.kd[k] * z[..., j]
    return T, l, F, l0, l0d


# --------------------------------------------------------------------------
# Initial state
# --------------------------------------------------------------------------

def initial_state(case, verbose=False, relative=False):
    """Positions and velocities (nb, 3) on inertial axes at t = 0, from the
    case physics: the quasi-static stretched chain on the attitude of the case,
    see bench/peers/README.md."""
    mu, Re, J = case.mu, case.Re, (case.J2, case.J3, case.J4)
    R = case.R
    gX = lambda rad: accel_np(np.stack([rad, np.zeros_like(rad), np.zeros_like(rad)], axis=-1), mu, Re, *J)[..., 0]
    gR = float(gX(np.array(R)))
    th, ph, thd, phd = case.theta, case.phi, case.thetadot, case.phidot
    m = case.mass
    fin = ~case.inf
    nb = len(m)

    def positions(lengths):
        p = np.concatenate(([0.0], np.cumsum(lengths)))
        return p - case.ref_mean(p)

    l = case.l0.copy()
    T = None
    for it in range(200):
        if case.unstretched:
            # every segment at l0, no tension at t = 0; n^2 from step 1's
            # formula at those positions (below), the chain laid along e
            T = np.zeros(len(l))
            s = 1.0
            break
        x = positions(l)
        t = gX(R + x) - gR
        tm = case.ref_mean(t)
        n2 = (-gR - tm) / R
        f = t + n2 * x - tm
        mf = np.where(fin, np.where(fin, m, 0.0) * f, 0.0)
        if case.iinf is not None and case.iinf == nb - 1:
            T = -np.cumsum(mf)[:-1]              # from the lower end, sign flipped
        else:
            T = np.cumsum(mf[::-1])[::-1][1:]    # segment below body i: sum over j >= i
        w2 = n2 * (1.0 + case.ecc)
        kappa = (phd**2 + math.cos(ph)**2 * (thd + math.sqrt(w2))**2
                 + n2 * (3 * math.cos(ph)**2 * math.cos(th)**2 - 1))
        s = kappa / (w2 + 2 * n2)
        # a series unit adds its static deformation s T/kd to the length
        # (docs/analytic/longitudinal-damper.md, "The damper in series")
        ser = case.series != 0
        lnew = case.l0 * (1.0 + s * T / case.EA)
        lnew[ser] += s * T[ser] / case.kd[ser]
        change = np.max(np.abs(lnew - l) / lnew)
        l = lnew
        if change < 4e-16:
            break
    else:
        raise CaseError(f"initial state: the length iteration did not converge (last change {change:.3g})")
    x = positions(l)
    n2 = (-gR - case.ref_mean(gX(R + x) - gR)) / R
    n = math.sqrt(n2)
    if not case.unstretched and np.any(s * T <= 0):
        raise CaseError("initial state: a segment is not in tension at the start "
                        f"(tensions {s * T}); the attitude cannot be held")
    if verbose:
        print(f"initial state: {it + 1} iterations, n = {n!r}, s = {s!r}", file=sys.stderr)
    case.eq_tension = s * T  # the equilibrium's tensions: a series unit starts at s T/kd
    case.eq_stretch = l - case.l0  # and its stretches: a parallel damper starts relaxed there

    # stretch
    x = x * (1.0 + case.stretch / (x[-1] - x[0]))
    e = np.array([math.cos(ph) * math.cos(th), math.cos(ph) * math.sin(th), math.sin(ph)])
    a_in = np.array([-math.sin(th), math.cos(th), 0.0])
    d = x[:, None] * e
    if case.rings:
        # every shape at the positions before any closing-up; displacements add
        sh = np.clip(2 * (x - x[0]) / (x[-1] - x[0]) - 1, -1.0, 1.0)
        u = {dirn: npleg.legval(sh, np.array(c)) for dirn, c in case.rings}
        a_out = np.cross(e, a_in)
        ui = u.get("in-plane", np.zeros(nb))
        uo = u.get("out-of-plane", np.zeros(nb))
        ul = u.get("longitudinal", np.zeros(nb))
        if "in-plane" in u or "out-of-plane" in u:
            # close up along the line: every piece keeps its length, the
            # squared lateral difference the sum of both directions'; then
            # one constant shift keeps the CM where it was
            xb = x.copy()
            xn = x.copy()
            for i in range(1, nb):
                dx = xb[i] - xb[i - 1]
                du2 = (ui[i] - ui[i - 1])**2 + (uo[i] - uo[i - 1])**2
                if du2 >= dx * dx:
                    raise CaseError("initial.ring: a lateral displacement exceeds a piece's length")
                xn[i] = xn[i - 1] + math.sqrt(dx * dx - du2)
            xn = xn - case.ref_mean(xn - xb)
            x = xn
        d = x[:, None] * e + ul[:, None] * e + ui[:, None] * a_in + uo[:, None] * a_out

    # velocities in the computation frame (X node, Y along-track, Z normal)
    w = n * math.sqrt(1.0 + case.ecc)
    V = w * R
    edot = (thd * math.cos(ph) * a_in
            + phd * np.array([-math.sin(ph) * math.cos(th), -math.sin(ph) * math.sin(th), math.cos(ph)]))
    zxd = np.stack([-d[:, 1], d[:, 0], np.zeros(nb)], axis=1)
    dv = x[:, None] * edot + w * zxd
    if case.impulse is not None:
        # step 6: dv on the orbital frame's axes at t = 0 (X radial, Y
        # along-track, Z orbit normal: the computation frame's), added to
        # that body's velocity after the state is built
        dv[case.names.index(case.impulse[0])] += case.impulse[1]
    vel = np.array([0.0, V, 0.0]) + dv
    pos = np.array([R, 0.0, 0.0]) + d
    ci, si = math.cos(case.incl), math.sin(case.incl)
    rot = np.array([[1.0, 0.0, 0.0], [0.0, ci, -si], [0.0, si, ci]])
    if relative:
        # the same state as offsets from the CM, formed before R and V are
        # added (no rounding of 7e6 m coordinates): for --initial-only
        rel_r = d - case.ref_mean(d)
        rel_v = dv - case.ref_mean(dv)
        rc = np.array([R, 0.0, 0.0]) + case.ref_mean(d)
        vc = np.array([0.0, V, 0.0]) + case.ref_mean(dv)
        return pos @ rot.T, vel @ rot.T, (rc @ rot.T, vc @ rot.T, rel_r @ rot.T, rel_v @ rot.T)
    return pos @ rot.T, vel @ rot.T


def damper_start(case, d=None, fcsv=None):
    """Each damper's state at t = 0 (docs/cases.md, "Bodies and tether").
    Without d: from the stretched equilibrium of initial_state, before any
    `stretch` or ring (a ringing start meets the damper's spring): a
    parallel damper's dashpot elongation is the segment's equilibrium
    stretch l - l0 (the damper relaxed), a series unit's deformation its
    static T/kd. With d ((nb, 3) positions or offsets from a record's t = 0
    row) and fcsv (that row's S.damper_force, or None): parallel
    z = l - l0 - F/kd (F = 0 without the column), series z = F/kd."""
    if d is None:
        return np.array([case.eq_tension[k] / case.kd[k] if case.series[k] else case.eq_stretch[k]
                         for k in case.damped])
    l = np.linalg.norm(d[1:] - d[:-1], axis=1)
    z = []
    for j, k in enumerate(case.damped):
        F = 0.0 if fcsv is None else fcsv[j]
        z.append(F / case.kd[k] if case.series[k] else l[k] - case.l0[k] - F / case.kd[k])
    return np.array(z)


def cm_state(case, r, v):
    if case.iinf is not None:
        return r[..., case.iinf, :], v[..., case.iinf, :]
    w = case.mass / case.mass.sum()
    return np.einsum("i,...ij->...j", w, r), np.einsum("i,...ij->...j", w, v)


def orf_axes(rc, vc):
    """Rows of (..., 3, 3): ORF x, y, z axes on inertial axes."""
    x = rc / np.linalg.norm(rc, axis=-1, keepdims=True)
    h = np.cross(rc, vc)
    z = h / np.linalg.norm(h, axis=-1, keepdims=True)
    y = np.cross(z, x)
    return np.stack([x, y, z], axis=-2)


def state_from_csv(case, path):
    """Inertial body states from the t = 0 row of a uniform CSV."""
    header, row = None, None
    with open(path) as f:
        for line in f:
            line = line.rstrip("\r\n")
            if not line.strip() or line.startswith("#"):
                continue
            if header is None:
                header = line.split(",")
                continue
            row = [float(v) for v in line.split(",")]
            break
    if header is None or row is None:
        raise CaseError(f"{path}: no header or no data row")
    col = dict(zip(header, row))
    if col.get("t", None) != 0.0:
        raise CaseError(f"{path}: the first row is not t = 0")
    try:
        rc = np.array([col["cm.rx"], col["cm.ry"], col["cm.rz"]])
        vc = np.array([col["cm.vx"], col["cm.vy"], col["cm.vz"]])
        off = np.array([[col[f"{b}.{c}"] for c in ("x", "y", "z")] for b in case.names])
        voff = np.array([[col[f"{b}.{c}"] for c in ("vx", "vy", "vz")] for b in case.names])
    except KeyError as exc:
        raise CaseError(f"{path}: missing column {exc.args[0]}")
    Q = orf_axes(rc, vc)  # rows: axes; inertial = offset @ Q
    fs = None
    names = [f"{case.piece_names[k]}.damper_force" for k in case.damped]
    if names and all(n in col for n in names):
        fs = [col[n] for n in names]
    elif any(case.series[k] for k in case.damped):
        # a series unit's deformation is not in the geometry: z = S.damper_force/kd
        raise CaseError(f"{path}: missing column {[n for n in names if n not in col][0]} (a series unit's state)")
    return rc + off @ Q, vc + voff @ Q, fs


# --------------------------------------------------------------------------
# Output
# --------------------------------------------------------------------------

def g17(x):
    return "%.17g" % x


def bows(off):
    """line.bow_in, line.bow_out (docs/output-format.md): the largest distance
    of any body or bead between the ends from the line through the end
    bodies, along a = n x e (across it in the orbit plane) and along n (out
    of it), e the line's unit direction and n the unit part of the ORF z axis
    normal to e. off: (nt, nb, 3) offsets on ORF axes."""
    nt, nb = off.shape[0], off.shape[1]
    if nb < 3:
        return np.zeros(nt), np.zeros(nt)
    line = off[:, -1, :] - off[:, 0, :]
    e = line / np.linalg.norm(line, axis=1)[:, None]
    zax = np.array([0.0, 0.0, 1.0])
    nz = zax[None, :] - e[:, 2:3] * e
    nz = nz / np.linalg.norm(nz, axis=1)[:, None]
    a = np.cross(nz, e)
    p = off[:, 1:-1, :] - off[:, 0:1, :]
    return (np.max(np.abs(np.einsum("tij,tj->ti", p, a)), axis=1),
            np.max(np.abs(np.einsum("tij,tj->ti", p, nz)), axis=1))


def write_csv(case, path, t, r, v, rel=None, z=None):
    """Uniform CSV (docs/output-format.md), written atomically.  r, v: (nt,
    nb, 3) inertial; or rel = (rc, vc, dr, dv): the CM state (nt, 3) and the
    bodies' inertial offsets from it (nt, nb, 3)."""
    if rel is None:
        rc, vc = cm_state(case, r, v)
        dr, dv = r - rc[:, None, :], v - vc[:, None, :]
    else:
        rc, vc, dr, dv = rel
    Q = orf_axes(rc, vc)                           # (nt, 3, 3)
    off = np.einsum("tab,tib->tia", Q, dr)
    voff = np.einsum("tab,tib->tia", Q, dv)
    T, l, Fd, l0t, l0dt = tensions(case, dr, dv, t, z)
    line = off[:, -1, :] - off[:, 0, :]
    theta = np.arctan2(line[:, 1], line[:, 0])
    phi = np.arcsin(line[:, 2] / np.linalg.norm(line, axis=1))
    cols = ["t", "cm.rx", "cm.ry", "cm.rz", "cm.vx", "cm.vy", "cm.vz"]
    blocks = [t[:, None], rc, vc]
    for i, b in enumerate(case.names):
        cols += [f"{b}.{c}" for c in ("x", "y", "z", "vx", "vy", "vz")]
        blocks += [off[:, i, :], voff[:, i, :]]
    for k, s in enumerate(case.piece_names):
        cols += [f"{s}.tension", f"{s}.length"]
        blocks += [T[:, k:k + 1], l[:, k:k + 1]]
    cols += ["line.theta", "line.phi", "line.bow_in", "line.bow_out"]
    bow_in, bow_out = bows(off)
    blocks += [theta[:, None], phi[:, None], bow_in[:, None], bow_out[:, None]]
    for k in case.damped:
        cols.append(f"{case.piece_names[k]}.damper_force")
        blocks.append(Fd[:, k:k + 1])
    if case.crawl is not None:
        # docs/output-format.md, "Crawl columns"
        for k in case.crawl_segs:
            cols += [f"{case.piece_names[k]}.l0", f"{case.piece_names[k]}.l0_rate"]
            blocks += [l0t[:, k:k + 1], l0dt[:, k:k + 1]]
        # specific force: the tether forces on each body over its mass, ORF axes
        seg = off[:, 1:, :] - off[:, :-1, :]
        u = seg / np.linalg.norm(seg, axis=-1, keepdims=True)
        Fv = T[:, :, None] * u
        f = np.zeros_like(off)
        f[:, :-1, :] += Fv
        f[:, 1:, :] -= Fv
        f = f / case.mass[None, :, None]
        for i, b in enumerate(case.names):
            if case.inf[i]:
                continue
            cols += [f"{b}.fx", f"{b}.fy", f"{b}.fz"]
            blocks.append(f[:, i, :])
        if case.crawler is not None:
            c = case.crawler
            e = u[:, c, :]                     # the segment above the crawler, lower to upper end
            nz = np.array([0.0, 0.0, 1.0])[None, :] - e[:, 2:3] * e
            nz = nz / np.linalg.norm(nz, axis=1)[:, None]
            a = np.cross(nz, e)
            fc = f[:, c, :]
            b = case.names[c]
            cols += [f"{b}.f_along", f"{b}.f_across", f"{b}.f_normal"]
            blocks += [np.sum(fc * e, axis=1)[:, None], np.sum(fc * a, axis=1)[:, None],
                       np.sum(fc * nz, axis=1)[:, None]]
    data = np.concatenate(blocks, axis=1)
    if not np.all(np.isfinite(data)):
        raise CaseError("non-finite values in the result")
    head = ["# tetherbench-csv: 1", f"# case: {case.id}", f"# generator: {GENERATOR}",
            f"# mu: {g17(case.mu)}", f"# Re: {g17(case.Re)}", f"# J2: {g17(case.J2)}",
            f"# J3: {g17(case.J3)}", f"# J4: {g17(case.J4)}"]
    head += [f"# body.{b}.mass: {'inf' if math.isinf(mb) else g17(mb)}"
             for b, mb in zip(case.names, case.mass)]
    head.append(",".join(cols))
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".peer-", suffix=".tmp", dir=d)
    try:
        with os.fdopen(fd, "w") as f:
            f.write("\n".join(head) + "\n")
            for rowv in data:
                f.write(",".join(map(g17, rowv.tolist())) + "\n")
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


# --------------------------------------------------------------------------
# Integration
# --------------------------------------------------------------------------

def counting(cls, counter):
    class Counting(cls):
        def _step_impl(self):
            ok, msg = super()._step_impl()
            if ok:
                counter["steps"] += 1
            return ok, msg
    Counting.__name__ = cls.__name__
    return Counting


def simulate_relative(case, out, rtol, method, t_end, dt_out, initial_from, use_numba, atol_offset=None):
    """The relative formulation: the CM (inertial) and every body's offset
    from it, so that the tether's geometry never rests on differences of
    6.7e6 m coordinates (docs/cases.md, 'Fair to a correct simulator')."""
    cpu0 = time.process_time()
    K = int(math.floor(t_end / dt_out * (1 + 1e-12) + 1e-9))
    t_eval = np.arange(K + 1) * dt_out
    if initial_from:
        r0, v0, zs = state_from_csv(case, initial_from)
        rc, vc = cm_state(case, r0, v0)
        dr, dv = r0 - rc, v0 - vc
    else:
        _, _, (rc, vc, dr, dv) = initial_state(case, relative=True)
    nb = len(case.names)
    z0 = damper_start(case, dr, zs) if initial_from else damper_start(case)
    y0 = np.concatenate((rc, vc, np.concatenate((dr, dv), axis=1).ravel(), z0))
    # offsets: rtol of the tether's size unless given (--atol-pos), rates that over 1/n
    ao = rtol * max(np.max(np.abs(dr)), 1.0) if atol_offset is None else atol_offset
    atol = np.concatenate(([rtol * np.linalg.norm(rc)] * 3, [rtol * np.linalg.norm(vc)] * 3,
                           np.tile([ao] * 3 + [ao * 1.2e-3] * 3, nb), [ao] * len(z0)))
    iinf = -1 if case.iinf is None else int(case.iinf)
    mass = np.where(case.inf, 0.0, case.mass)
    segs = seg_args(case, zindex(case, 6 + 6 * nb))
    grav = (case.mu, case.Re, case.J2, case.J3, case.J4)
    counter = {"n": 0, "steps": 0}
    kernel = _rhs_rel_jit if (use_numba and _rhs_rel_jit is not None) else _rhs_rel_loops

    def fun(t, y):
        counter["n"] += 1
        return kernel(y, np.empty_like(y), mass, case.invm, iinf, *segs(t), *grav)
    fun(0.0, y0)
    counter["n"] = 0
    classes = {"DOP853": DOP853, "Radau": Radau, "LSODA": LSODA}
    cpu1 = time.process_time()
    sol = solve_ivp(fun, (0.0, max(t_end, float(t_eval[-1]))), y0, method=counting(classes[method], counter),
                    t_eval=t_eval, dense_output=False, rtol=rtol, atol=atol)
    cpu2 = time.process_time()
    if sol.status != 0 or sol.y.shape[1] != len(t_eval):
        raise CaseError(f"integration failed: {sol.message}")
    Y = sol.y.T
    rc, vc = Y[:, 0:3], Y[:, 3:6]
    B = Y[:, 6:6 + 6 * nb].reshape(len(t_eval), nb, 6)
    Z = Y[:, 6 + 6 * nb:]
    dr, dv = B[:, :, :3], B[:, :, 3:]
    if iinf < 0:
        # recentre on the bodies' own mass centre (the integration keeps it to rounding)
        w = case.mass / case.mass.sum()
        cr = np.einsum("i,tij->tj", w, dr)
        cv = np.einsum("i,tij->tj", w, dv)
        rc, vc, dr, dv = rc + cr, vc + cv, dr - cr[:, None, :], dv - cv[:, None, :]
    write_csv(case, out, sol.t, None, None, (rc, vc, dr, dv), Z)
    cpu3 = time.process_time()
    print(f"inertial-peer (relative formulation): {case.id}: {method} rtol {rtol:g}: rhs evaluations "
          f"{sol.nfev}, steps {counter['steps']}; cpu {cpu2 - cpu1:.2f} s integrating, {cpu3 - cpu0:.2f} s total",
          file=sys.stderr)
    return cpu2 - cpu1, cpu3 - cpu0


def simulate(case, out, rtol, atol_pos=None, atol_vel=None, method="DOP853",
             t_end=None, dt_out=None, initial_from=None, use_numba=HAVE_NUMBA,
             initial_only=False, formulation="inertial"):
    cpu0 = time.process_time()
    if initial_only:
        # the t = 0 row alone, offsets formed without the rounding of the
        # inertial coordinates (for cross-checks of the initial state)
        _, _, (rc, vc, dr, dv) = initial_state(case, relative=True)
        write_csv(case, out, np.zeros(1), None, None, (rc[None], vc[None], dr[None], dv[None]),
                  damper_start(case)[None])
        return 0.0, time.process_time() - cpu0
    t_end = case.t_end if t_end is None else t_end
    dt_out = case.dt_out if dt_out is None else dt_out
    if formulation == "relative":
        return simulate_relative(case, out, rtol, method, t_end, dt_out, initial_from, use_numba, atol_pos)
    K = int(math.floor(t_end / dt_out * (1 + 1e-12) + 1e-9))
    t_eval = np.arange(K + 1) * dt_out
    if initial_from:
        r0, v0, zs = state_from_csv(case, initial_from)
        z0 = damper_start(case, r0, zs)
    else:
        r0, v0, _ = initial_state(case, relative=True)
        z0 = damper_start(case)
    y0 = np.concatenate((np.concatenate((r0, v0), axis=1).ravel(), z0))
    nb = len(case.names)
    # default absolute tolerances: rtol times the position scale (the CM's
    # orbit radius) and rtol times the orbital speed
    rc0, vc0 = cm_state(case, r0, v0)
    atol_pos = rtol * np.linalg.norm(rc0) if atol_pos is None else atol_pos
    atol_vel = rtol * np.linalg.norm(vc0) if atol_vel is None else atol_vel
    atol = np.concatenate((np.tile([atol_pos] * 3 + [atol_vel] * 3, nb), [atol_pos] * len(z0)))
    fun, counter = make_rhs(case, y0, use_numba)
    counter["steps"] = 0
    classes = {"DOP853": DOP853, "Radau": Radau, "LSODA": LSODA}
    if method not in classes:
        raise CaseError(f"--method: one of {', '.join(classes)}")
    extra = {}
    if method != "DOP853" and case.damped:
        raise CaseError("--method: DOP853 only with dampers (the Jacobian pattern is the bodies')")
    if method == "Radau":
        # body i's acceleration depends on bodies i-1, i, i+1 only
        blk = np.zeros((nb, nb), dtype=bool)
        for i in range(nb):
            blk[i, max(0, i - 1):i + 2] = True
        extra["jac_sparsity"] = np.kron(blk, np.ones((6, 6), dtype=bool))
    elif method == "LSODA":
        extra["lband"], extra["uband"] = 11, 11
    cpu1 = time.process_time()
    sol = solve_ivp(fun, (0.0, max(t_end, float(t_eval[-1]))), y0,
                    method=counting(classes[method], counter), t_eval=t_eval,
                    dense_output=False, rtol=rtol, atol=atol, **extra)
    cpu2 = time.process_time()
    if sol.status != 0 or sol.y.shape[1] != len(t_eval):
        raise CaseError(f"integration failed: {sol.message}")
    Y = sol.y.T[:, :6 * nb].reshape(len(t_eval), nb, 6)
    write_csv(case, out, sol.t, Y[:, :, :3], Y[:, :, 3:], z=sol.y.T[:, 6 * nb:])
    cpu3 = time.process_time()
    print(f"inertial-peer: {case.id}: {method} rtol {rtol:g} atol {atol_pos:.3g} m, "
          f"{atol_vel:.3g} m/s, {'numba' if use_numba else 'numpy'} rhs: "
          f"rhs evaluations {sol.nfev}, steps {counter['steps']}, "
          f"jacobians {sol.njev}, LU {sol.nlu}; cpu {cpu2 - cpu1:.2f} s integrating, "
          f"{cpu3 - cpu0:.2f} s total", file=sys.stderr)
    return cpu2 - cpu1, cpu3 - cpu0


# --------------------------------------------------------------------------
# Self-test
# --------------------------------------------------------------------------

def self_test():
    ok = True
    rng = np.random.default_rng(1)
    mu, Re = EARTH["mu"], EARTH["Re"]
    J = (EARTH["J2"], EARTH["J3"], EARTH["J4"])
    # each zonal term against a numerical gradient of its own potential
    # (4th-order central differences, h = 2 km: truncation ~(h/r)^4 ~ 1e-14)
    worst0 = 0.0
    for _ in range(100):
        r = rng.normal(size=3)
        r = r / np.linalg.norm(r) * rng.uniform(6.6e6, 8e6)
        a0 = accel_np(r, mu, Re, 0, 0, 0)
        worst0 = max(worst0, np.max(np.abs(a0 + mu * r / np.linalg.norm(r)**3)) / np.linalg.norm(a0))
    print(f"self-test: point-mass term vs -mu r/r^3: worst relative {worst0:.2e}")
    ok &= worst0 < 1e-15
    for n, Jn in ((2, J[0]), (3, J[1]), (4, J[2])):
        Js = [0.0, 0.0, 0.0]
        Js[n - 2] = Jn
        worst = 0.0
        for _ in range(100):
            r = rng.normal(size=3)
            r = r / np.linalg.norm(r) * rng.uniform(6.6e6, 8e6)
            U = lambda p: zonal_potential(p, mu, Re, *Js)
            h = 2000.0
            g = np.array([-(8 * (U(r + h * e) - U(r - h * e)) - (U(r + 2 * h * e) - U(r - 2 * h * e))) / (12 * h)
                          for e in np.eye(3)])
            a = accel_np(r, mu, Re, *Js) - accel_np(r, mu, Re, 0, 0, 0)
            worst = max(worst, np.max(np.abs(a - g)) / np.linalg.norm(a))
        print(f"self-test: J{n} acceleration vs numerical gradient of U: worst relative {worst:.2e}")
        ok &= worst < 1e-9

    # a chain with beads, damping, zonal terms: loop kernel (numba or not) vs numpy
    case = _test_case()
    r0, v0 = initial_state(case)
    y = np.concatenate((r0, v0), axis=1).ravel()
    y = y + rng.normal(size=y.size) * 1e-3
    args = (case.invm, *seg_args(case, zindex(case, 6 * len(case.names)))(0.0),
            case.mu, case.Re, case.J2, case.J3, case.J4)
    a1 = _rhs_numpy(y, *args)
    a2 = _rhs_loops(y, np.empty_like(y), *args)
    d = np.max(np.abs(a1 - a2) / (np.abs(a1) + 1e-30))
    print(f"self-test: loop vs numpy right-hand side: worst relative {d:.2e}")
    ok &= d < 1e-12
    if HAVE_NUMBA:
        a3 = _rhs_jit(y, np.empty_like(y), *args)
        d = np.max(np.abs(a3 - a2) / (np.abs(a2) + 1e-30))
        print(f"self-test: numba vs loop right-hand side: worst relative {d:.2e}")
        ok &= d < 1e-12

    # relative equilibrium: spherical gravity, on the vertical at rest, every
    # body's acceleration is the centripetal -n^2 r of the common rotation
    case = _test_case(J2=0.0, J4=0.0, theta=0.0)
    r0, v0 = initial_state(case)
    acc = _rhs_numpy(np.concatenate((r0, v0), axis=1).ravel(), case.invm,
                     *seg_args(case, zindex(case, 6 * len(case.names)))(0.0),
                     case.mu, case.Re, 0.0, 0.0, 0.0).reshape(-1, 6)[:, 3:]
    rc, vc = cm_state(case, r0, v0)
    n2 = (np.linalg.norm(vc) / np.linalg.norm(rc))**2
    res = np.max(np.abs(acc + n2 * r0))
    # floor: positions ~R carry rounding eps R, so tether forces carry EA/l0 eps R
    floor = np.finfo(float).eps * np.linalg.norm(rc) * np.max(case.EA / case.l0 * case.invm[1:])
    print(f"self-test: vertical equilibrium residual {res:.2e} m/s^2 "
          f"({res / floor:.2f} x the rounding floor eps R EA/(l0 m))")
    ok &= res < 4 * floor
    ok &= _self_test_crawl(rng)
    ok &= _self_test_series(rng)
    print("self-test:", "passed" if ok else "FAILED")
    return 0 if ok else 1


def _self_test_crawl(rng):
    """The crawl laws against the figures of docs/analytic/elevator-control-laws.md,
    dl' against a difference of dl, and the right-hand side with a crawl and
    dampers: loop kernel vs numpy."""
    ok = True
    re = CrawlLaw({"law": "re", "distance": 10, "alpha_inv": 400, "gamma": 4, "delay": 1000})
    a, g = 1 / 400.0, 4.0
    peak = re.eval(1000 + math.log(g) / a)[1]
    want = 10 * a * (g / (g + 1))**(g + 1)            # 0.008192 m/s
    d1 = abs(peak / want - 1)
    t_c = 1000 - 400 * math.log(math.expm1(-math.log1p(-1e-3) / g))
    d2 = abs(re.eval(t_c)[0] / (10 * (1 - 1e-3)) - 1)
    print(f"self-test: RE peak speed {peak:.8g} m/s (docs 0.008192): {d1:.1e}; dl(t_c) = (1 - tau) D: {d2:.1e}")
    ok &= d1 < 1e-12 and d2 < 1e-12 and abs(t_c - 4317.36975) < 1e-5
    worst = 0.0
    for law, D, V in (("mht", 10, 2.0101671e-3), ("mimcl", 4000, 1.2061003), ("mimcl", 9.75, 2.9398694e-3)):
        L = CrawlLaw({"law": law, "distance": D, "alpha_inv": 400, "gamma": 4, "chi": 0.2})
        dv = abs(L.V / V - 1)
        # dl continuous at the phase joins and D at the end; dl' = d(dl)/dt
        joins = [L.T1, L.T1 + L.T2, L.t_end]
        jump = max(abs(L.eval(tj - 1e-9)[0] - L.eval(tj + 1e-9)[0]) for tj in joins) / D
        h = 1e-3
        der = max(abs((L.eval(t + h)[0] - L.eval(t - h)[0]) / (2 * h) - L.eval(t)[1]) / L.V
                  for t in rng.uniform(0, L.t_end, 200))
        end = abs(L.eval(L.t_end)[0] - D) / D
        print(f"self-test: {law} D = {D} m: V {L.V:.8g} m/s (docs {V}) {dv:.1e}; join jump {jump:.1e} D, "
              f"dl' vs difference {der:.1e} V, end {end:.1e} D")
        worst = max(worst, dv / 1e-7, jump / 1e-9, der / 1e-6, end / 1e-14)
    ok &= worst < 1
    text = f"""
id: self-test-crawl
gravity: {{mu: {EARTH['mu']!r}, Re: {EARTH['Re']!r}, J2: {EARTH['J2']!r}}}
orbit: {{altitude: 400.0e+3, inclination_deg: 28.5}}
bodies: [{{name: a, mass: 1.0e+4}}, {{name: b, mass: 2.0e+5}}, {{name: c, mass: 5.0e+3}}, {{name: d, mass: 1.0e+4}}]
tether:
  - {{name: s1, length: 1.0e+4, EA: 5.5e+4, damper: {{stiffness: 5.5, dashpot: 140.0}}}}
  - {{name: s2, length: 1000.0, EA: 5.5e+4, damping: 20.0}}
  - {{name: s3, length: 9000.0, EA: 5.5e+4, damper: {{stiffness: 6.1, dashpot: 85.0}}}}
crawl: {{law: re, distance: 10, alpha_inv: 100, gamma: 4, delay: 500, start: 100, lengthens: s2, shortens: s3, balances: s1}}
run: {{t_end: 1000, dt_out: 5}}
"""
    path = os.path.join(tempfile.gettempdir(), f"peer-self-test-crawl-{os.getpid()}.yaml")
    with open(path, "w") as f:
        f.write(text)
    try:
        case = Case(path)
    finally:
        os.unlink(path)
    fb = case.crawl_coef[0]
    print(f"self-test: balances: f = {fb!r} (m_c / m_0 = {5e3 / 1e4!r})")
    ok &= fb == 0.5
    r0, v0, (_, _, d0, _) = initial_state(case, relative=True)
    z0 = damper_start(case)
    y = np.concatenate((np.concatenate((r0, v0), axis=1).ravel(), z0))
    y = y + rng.normal(size=y.size) * 1e-3
    zi = zindex(case, 6 * len(case.names))
    args = (case.invm, *seg_args(case, zi)(640.0), case.mu, case.Re, case.J2, case.J3, case.J4)
    a1 = _rhs_numpy(y, *args)
    a2 = _rhs_loops(y, np.zeros_like(y), *args)
    d = np.max(np.abs(a1 - a2) / (np.abs(a1) + 1e-30))
    print(f"self-test: crawl and dampers, loop vs numpy right-hand side: worst relative {d:.2e}")
    ok &= d < 1e-12
    return ok


def _case_from_text(text, tag):
    path = os.path.join(tempfile.gettempdir(), f"peer-self-test-{tag}-{os.getpid()}.yaml")
    with open(path, "w") as f:
        f.write(text)
    try:
        return Case(path)
    finally:
        os.unlink(path)


def _ringdown_case(kd, arrangement="series", stretch=0.0, c=420.44820762685737):
    """The ring-down dumbbell of docs/analytic/longitudinal-damper.md: 2 x
    5000 kg on 10 km, EA = 2.5e5 N (k = 25 N/m, omega0 = 0.1 rad/s), 300 km
    equatorial, point mass; c the series rule's c_opt = 2^(3/4) kd/omega0."""
    return _case_from_text(f"""
id: self-test-series
gravity: {{mu: 3.986004418e+14, Re: 6378137.0}}
orbit: {{altitude: 300.0e+3, inclination_deg: 0}}
bodies: [{{name: lower, mass: 5000}}, {{name: upper, mass: 5000}}]
tether:
  - {{name: tether, length: 1.0e+4, EA: 2.5e+5, damper: {{stiffness: {kd!r}, dashpot: {c!r}, arrangement: {arrangement}}}}}
initial: {{stretch: {stretch!r}}}
run: {{t_end: 620, dt_out: 0.5}}
""", "series")


def _fit_ring(t, y, sigma, omega, lam, Om):
    """Decay and frequency of the damped pair in y(t): variable projection
    on y = a + b cos Om t + c sin Om t + e^(-sigma t) (A cos omega t +
    B sin omega t) + C e^(-lam t) (the libration's modulation of the stretch
    at its frequency Om, the pair, the unit's real root)."""
    from scipy.optimize import least_squares
    tt = t - t[0]
    def basis(p):
        sg, om, lm = p
        e = np.exp(-sg * tt)
        return np.stack([np.ones_like(tt), np.cos(Om * tt), np.sin(Om * tt), e * np.cos(om * tt), e * np.sin(om * tt),
                         np.exp(-lm * tt)], axis=1)
    def res(p):
        X = basis(p)
        beta = np.linalg.lstsq(X, y, rcond=None)[0]
        return X @ beta - y
    sol = least_squares(res, [sigma, omega, lam], x_scale=[sigma, omega, lam], xtol=1e-15, ftol=1e-15, gtol=1e-15)
    return sol.x[0], sol.x[1], float(np.max(np.abs(sol.fun)))


def _self_test_series(rng):
    """The series unit (docs/analytic/longitudinal-damper.md, "The damper in
    series"): its static deformation, the equilibrium it holds, the
    right-hand side (loop vs numpy, a slack tether included) and the tuned
    ring-down's decay and frequency against the series quintic."""
    ok = True
    # statics: z = T/kd, the tether's own stretch T l0/EA; kd = EA/l0 makes
    # them equal (the report's statement), kd = EA/(2 l0) the unit's twice
    for kd, want in ((25.0, 1.0), (12.5, 2.0)):
        case = _ringdown_case(kd)
        _, _, (rc, vc, dr, dv) = initial_state(case, relative=True)
        z0 = damper_start(case)
        l = np.linalg.norm(dr[1] - dr[0])
        ratio = z0[0] / (l - case.l0[0] - z0[0])
        # the unit creeps by (T - kd z)/c at the start: zero in the equilibrium,
        # to the rounding of l (eps l EA/(l0 c) of it)
        floor = np.finfo(float).eps * l * case.EA[0] / case.l0[0] / case.cd[0]
        y = np.concatenate((rc, vc, np.concatenate((dr, dv), axis=1).ravel(), z0))
        segs = seg_args(case, zindex(case, 6 + 6 * len(case.names)))(0.0)
        dy = _rhs_rel_loops(y, np.zeros_like(y), case.mass, case.invm, -1, *segs,
                            case.mu, case.Re, case.J2, case.J3, case.J4)
        print(f"self-test: series unit kd = {kd:g} N/m: deformation {z0[0]!r} m, tether stretch "
              f"{l - case.l0[0] - z0[0]!r} m, ratio {ratio:.15f} (want {want:g}); creep {dy[-1]:.1e} m/s "
              f"({abs(dy[-1]) / floor:.2f} x the rounding floor)")
        ok &= abs(ratio - want) < 1e-12 and abs(dy[-1]) < 4 * floor
        if kd == 25.0:
            # docs: 4.018301428604 m each
            ok &= abs(z0[0] - 4.018301428604) < 1e-11
    # right-hand side: a chain of series and parallel units, one tether slack
    case = _case_from_text(f"""
id: self-test-series-chain
gravity: {{mu: {EARTH['mu']!r}, Re: {EARTH['Re']!r}, J2: {EARTH['J2']!r}, J3: {EARTH['J3']!r}}}
orbit: {{altitude: 400.0e+3, inclination_deg: 28.5}}
bodies: [{{name: a, mass: 1.0e+4}}, {{name: b, mass: 2.0e+5}}, {{name: c, mass: 5.0e+3}}, {{name: d, mass: 1.0e+4}}]
tether:
  - {{name: s1, length: 1.0e+4, EA: 5.5e+4, damper: {{stiffness: 5.5, dashpot: 395.0, arrangement: series}}}}
  - {{name: s2, length: 1000.0, EA: 5.5e+4, damper: {{stiffness: 55.0, dashpot: 140.0}}}}
  - {{name: s3, length: 9000.0, EA: 5.5e+4, damper: {{stiffness: 6.1, dashpot: 240.0, arrangement: series}}}}
initial: {{in_plane_deg: 10}}
run: {{t_end: 1000, dt_out: 5}}
""", "series-chain")
    r0, v0, (_, _, d0, _) = initial_state(case, relative=True)
    z0 = damper_start(case)
    l3 = np.linalg.norm(d0[3] - d0[2])
    z0[-1] = 1.5 * (l3 - case.l0[2])   # s3's unit deformed past the segment's stretch: the tether is slack
    y = np.concatenate((np.concatenate((r0, v0), axis=1).ravel(), z0))
    y[:-3] = y[:-3] + rng.normal(size=y.size - 3) * 1e-3
    args = (case.invm, *seg_args(case, zindex(case, 6 * len(case.names)))(0.0),
            case.mu, case.Re, case.J2, case.J3, case.J4)
    a1 = _rhs_numpy(y, *args)
    a2 = _rhs_loops(y, np.zeros_like(y), *args)
    d = np.max(np.abs(a1 - a2) / (np.abs(a1) + 1e-30))
    T, _, F, _, _ = tensions(case, r0[None], v0[None], None, z0[None])
    print(f"self-test: series units, loop vs numpy right-hand side: worst relative {d:.2e}; "
          f"slack s3: tension {T[0, 2]!r}, unit relaxing at {a2[-1]:.4e} m/s (-kd z/c {-6.1 * y[-1] / 240.0:.4e})")
    ok &= d < 1e-12 and T[0, 2] == 0.0 and abs(a2[-1] / (-6.1 * y[-1] / 240.0) - 1) < 1e-15 and T[0, 0] > 0
    if HAVE_NUMBA:
        a3 = _rhs_jit(y, np.zeros_like(y), *args)
        d = np.max(np.abs(a3 - a2) / (np.abs(a2) + 1e-30))
        print(f"self-test: series units, numba vs loop right-hand side: worst relative {d:.2e}")
        ok &= d < 1e-12
    # the tuned ring-down (damper-series-ringdown, run to 620 s): decay and
    # frequency fitted from one period to eight against the series quintic
    # (tetherbench analytic damper-dumbbell m1=5000 m2=5000 EA=2.5e5
    # length=1e4 altitude=300e3 damper_stiffness=25 dashpot=420.44820762685737
    # arrangement=series: decay_longitudinal, omega_longitudinal and the
    # libration's omega_libration); the same numbers read as a parallel
    # damper (without arrangement=series: decay 0.014178303395172353) must miss
    want_s, want_w, om_lib = 0.01741344334299888, 0.082276275429995036, 0.0020026908590003098
    m, k, kd, c = 2500.0, 25.0, 25.0, 420.44820762685737
    lam = -min(np.roots([m * c, m * (k + kd), k * c, k * kd]).real)  # the unit's real root
    fits = {}
    for arr in ("series", "parallel"):
        case = _ringdown_case(25.0, arr, stretch=1.0)
        path = os.path.join(tempfile.gettempdir(), f"peer-self-test-ring-{os.getpid()}.csv")
        try:
            simulate_relative(case, path, 1e-12, "DOP853", case.t_end, case.dt_out, None, HAVE_NUMBA)
            with open(path) as f:
                lines = [ln for ln in f if not ln.startswith("#")]
        finally:
            if os.path.exists(path):
                os.unlink(path)
        head = lines[0].strip().split(",")
        data = np.array([[float(v) for v in ln.split(",")] for ln in lines[1:]])
        t, l = data[:, head.index("t")], data[:, head.index("tether.length")]
        T0 = 2 * math.pi / want_w
        sel = (t >= T0) & (t <= 8 * T0)
        fits[arr] = _fit_ring(t[sel], l[sel], want_s, want_w, lam, om_lib)
    sg, om, resid = fits["series"]
    ds, dw = abs(sg - want_s) / want_w, abs(om - want_w) / want_w
    dp = abs(fits["parallel"][0] - want_s) / want_w
    print(f"self-test: series ring-down: decay {sg:.10g} 1/s, omega {om:.10g} rad/s against the quintic's "
          f"{want_s:.10g}, {want_w:.10g}: {ds:.1e}, {dw:.1e} omega (fit residual {resid:.1e} m); "
          f"read as parallel: decay {fits['parallel'][0]:.6g} ({dp:.1e} omega off)")
    # 1e-6 omega: the tolerance of the suite's own fit of this run (docs:
    # measured 2.6e-8, 1.4e-7 omega); a dashpot 2e-5 off at c_opt/4 moves
    # the derived decay by 1.5e-6 omega
    ok &= ds < 1e-6 and dw < 1e-6 and dp > 1e-2
    return ok


def _test_case(J2=EARTH["J2"], J4=EARTH["J4"], theta=0.1):
    text = f"""
id: self-test
gravity: {{mu: {EARTH['mu']!r}, Re: {EARTH['Re']!r}, J2: {J2!r}, J4: {J4!r}}}
orbit: {{altitude: 300.0e+3, inclination_deg: 40}}
bodies: [{{name: a, mass: 1000.0}}, {{name: b, mass: 50.0}}, {{name: c, mass: 300.0}}]
tether:
  - {{name: s1, length: 3000.0, EA: 5.0e+4, damping: 10.0, mass: 20.0, beads: 4, discretisation: cell}}
  - {{name: s2, length: 2000.0, EA: 5.0e+4, damping: 0.0, mass: 10.0, beads: 3, discretisation: node}}
initial: {{in_plane: {theta!r}}}
run: {{orbits: 1, dt_out: 10.0}}
"""
    path = os.path.join(tempfile.gettempdir(), f"peer-self-test-{os.getpid()}.yaml")
    with open(path, "w") as f:
        f.write(text)
    try:
        return Case(path)
    finally:
        os.unlink(path)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case", nargs="?", help="case file (YAML)")
    ap.add_argument("-o", "--output", help="output CSV (default ID.csv)")
    ap.add_argument("--rtol", type=float, default=1e-12)
    ap.add_argument("--atol-pos", type=float, help="m (default rtol * orbit radius)")
    ap.add_argument("--atol-vel", type=float, help="m/s (default rtol * orbital speed)")
    ap.add_argument("--method", default="DOP853", choices=["DOP853", "Radau", "LSODA"])
    ap.add_argument("--t-end", type=float)
    ap.add_argument("--dt-out", type=float)
    ap.add_argument("--initial-from", metavar="CSV")
    ap.add_argument("--beads", type=int, help="bead count of every massive segment")
    ap.add_argument("--no-numba", action="store_true", help="numpy right-hand side")
    ap.add_argument("--initial-only", action="store_true",
                    help="write the t = 0 row only, offsets formed before the orbit radius is added")
    ap.add_argument("--formulation", default="inertial", choices=["inertial", "relative"],
                    help="inertial body states (default), or the CM and every body's offset from it")
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args(argv)
    if a.self_test:
        return self_test()
    if not a.case:
        ap.error("a case file is required")
    try:
        case = Case(a.case, a.beads)
        out = a.output or f"{case.id}.csv"
        simulate(case, out, a.rtol, a.atol_pos, a.atol_vel, a.method, a.t_end, a.dt_out,
                 a.initial_from, HAVE_NUMBA and not a.no_numba, a.initial_only, a.formulation)
    except (CaseError, OSError, KeyError, yaml.YAMLError) as exc:
        print(f"inertial-peer: {a.case}: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
