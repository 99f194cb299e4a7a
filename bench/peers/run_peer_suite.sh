#!/usr/bin/env bash
# Runs the inertial peer (inertial_peer.py) on every built-in case at each
# rtol given (default 1e-10 1e-12), validates each output with tetherbench and
# prints one line per check.
#
#   bench/peers/run_peer_suite.sh [RTOL...]
#
# Environment:
#   PEER_OUT      output directory (default /tmp/peer-out): ID.rRTOL.csv, .log
#   TETHERBENCH   the tetherbench binary (default /tmp/peer-base/build/cli/tetherbench,
#                 a private build of a snapshot of the tree)
#   PEER_TIMEOUT  seconds allowed per peer run (default 600)
#   PEER_CASES    space-separated case ids (default: every testcases/*.yaml);
#                 `elevator` stands for the elevator (crawler) cases,
#                 testcases/elevator-*.yaml
#   PEER_ARGS     extra arguments for the peer (e.g. "--method Radau")
#   PEER_ELEVATOR_ARGS  arguments for the elevator cases only, before
#                 PEER_ARGS (default "--formulation relative": the inertial
#                 formulation's rounding of the 6.8e6 m coordinates fails
#                 their history checks, bench/peers/README.md)
#
#   TETHERBENCH_CASES  the case sources that binary was built from (default
#                 BINARY/../../testcases, i.e. the snapshot's testcases/)
#
# The peer reads the case files of this tree's testcases/. Validation passes
# the case id; when the tetherbench binary rejects its own built-in copy of
# that case (an older binary that does not know the `gravity: J2:` keys),
# it validates against a copy of a case file with those keys written as
# `zonal: [J2, ...]` (allowed only when the values are Earth's): this tree's
# file (marked "*") or, when the binary cannot read that one either (newer
# keys), the file the binary was built from (marked "+"; same physics, the
# binary's checks and tolerances).
# Exit status: 0 when every check passed, 1 otherwise.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
py=/usr/bin/python3
tb=${TETHERBENCH:-/tmp/peer-base/build/cli/tetherbench}
tb_cases=${TETHERBENCH_CASES:-$(cd "$(dirname "$tb")/../.." 2>/dev/null && pwd)/testcases}
out=${PEER_OUT:-/tmp/peer-out}
limit=${PEER_TIMEOUT:-600}
read -r -a extra <<<"${PEER_ARGS:-}"
read -r -a elev_extra <<<"${PEER_ELEVATOR_ARGS---formulation relative}"
rtols=("$@")
[ ${#rtols[@]} -gt 0 ] || rtols=(1e-10 1e-12)

[ -x "$tb" ] || { echo "run_peer_suite: no tetherbench binary at $tb (set TETHERBENCH)" >&2; exit 2; }
mkdir -p "$out/cases"

if [ -n "${PEER_CASES:-}" ]; then
  read -r -a given <<<"$PEER_CASES"
  ids=()
  for id in "${given[@]}"; do
    if [ "$id" = elevator ]; then
      for f in "$root"/testcases/elevator-*.yaml; do ids+=("$(basename "$f" .yaml)"); done
    else
      ids+=("$id")
    fi
  done
else
  ids=()
  for f in "$root"/testcases/*.yaml; do ids+=("$(basename "$f" .yaml)"); done
fi

# A copy of a case file with explicit Earth zonal coefficients written in the
# older `zonal: [J2, ...]` form.
old_form() {
  "$py" - "$1" <<'EOF'
import re, sys
EARTH = {"J2": 1.08262668e-3, "J3": -2.53265649e-6, "J4": -1.61962159e-6}
out, zonal, at, in_gravity = [], [], None, False
for ln in open(sys.argv[1]).read().split("\n"):
    if re.match(r"^gravity:\s*(#.*)?$", ln):
        in_gravity = True
        out.append(ln)
        continue
    if in_gravity and ln and not ln[0].isspace():
        in_gravity = False
    m = re.match(r"^\s+(J[234]):\s*([^#\s]+)", ln) if in_gravity else None
    if m:
        if float(m.group(2)) != EARTH[m.group(1)]:
            sys.exit(f"{sys.argv[1]}: {m.group(1)} is not Earth's value")
        zonal.append(m.group(1))
        at = len(out) if at is None else at
        continue
    out.append(ln)
if zonal:
    out.insert(at, "  zonal: [%s]" % ", ".join(zonal))
sys.stdout.write("\n".join(out))
EOF
}

# One line per check from validate's JSON; exit 1 when a check failed.
table='
import json, sys
case, rtol, cpu = sys.argv[1:4]
doc = json.load(sys.stdin)
for c in doc["checks"]:
    print("%-30s %-6s %-22s %-24.17g %-9.2e %-8.1e %-5s %8s" % (case, rtol, c["name"], c["measured"],
          c["rel_error"], c["tolerance"], "pass" if c["passed"] else "FAIL", cpu or "-"))
sys.exit(0 if doc["passed"] else 1)
'

printf '%-30s %-6s %-22s %-24s %-9s %-8s %-5s %8s\n' case rtol check measured rel.err tol result cpu_s
status=0
for id in "${ids[@]}"; do
  yaml="$root/testcases/$id.yaml"
  case_args=()
  case "$id" in elevator-*) case_args=("${elev_extra[@]}") ;; esac
  for rtol in "${rtols[@]}"; do
    csv="$out/$id.r$rtol.csv"
    log="$out/$id.r$rtol.log"
    rc=0
    timeout "$limit" "$py" "$here/inertial_peer.py" "$yaml" -o "$csv" --rtol "$rtol" "${case_args[@]}" "${extra[@]}" \
      >"$log" 2>&1 || rc=$?
    cpu=$(sed -n 's/.*cpu \([0-9.]*\) s integrating.*/\1/p' "$log" | tail -1)
    if [ $rc -ne 0 ]; then
      what="peer-failed(rc=$rc)"; [ $rc -eq 124 ] && what="TIMEOUT(${limit}s)"
      printf '%-30s %-6s %-22s %-24s %-9s %-8s %-5s %8s\n' "$id" "$rtol" - - - - "$what" -
      tail -3 "$log" | sed 's/^/    /'
      status=1
      continue
    fi
    mark=""
    vrc=0
    json=$("$tb" validate "$id" "$csv" --json 2>"$out/$id.r$rtol.validate.err") || vrc=$?
    if [ $vrc -eq 2 ] && grep -q "^testcases/$id.yaml:" "$out/$id.r$rtol.validate.err"; then
      # the binary's built-in copy is unreadable to it: try this tree's case
      # file, then the binary's own source copy, in the older gravity form
      for src in "$yaml" "$tb_cases/$id.yaml"; do
        [ -f "$src" ] || continue
        mark="*"; [ "$src" = "$yaml" ] || mark="+"
        old_form "$src" >"$out/cases/$id.yaml" || continue
        vrc=0
        json=$("$tb" validate "$out/cases/$id.yaml" "$csv" --json 2>"$out/$id.r$rtol.validate.err") || vrc=$?
        [ $vrc -eq 2 ] || break
      done
    fi
    if [ $vrc -eq 2 ] || [ -z "$json" ]; then
      printf '%-30s %-6s %-22s %-24s %-9s %-8s %-5s %8s\n' "$id$mark" "$rtol" - - - - "BAD-INPUT" "$cpu"
      sed 's/^/    /' "$out/$id.r$rtol.validate.err"
      status=1
      continue
    fi
    "$py" -c "$table" "$id$mark" "$rtol" "$cpu" <<<"$json" || status=1
  done
done
exit $status
