#!/usr/bin/env python3
"""payload-cli limit --trajectory-csv end to end: runs `limit PROJECT --trajectory-csv --samples --json` and
`solve PROJECT --csv`, then checks the limit CSV: same header as solve's, every cell a
number, at least --samples rows (16 more per mesh interval), first/last rows at the task's
q0/qf (and rest), torques within [Uminus, Uplus] but where a motor switches inside a mesh
interval (the unclipped Hermite-Simpson quadratic: at most 15 % of the rows, by at most
0.3 K1 — a quadratic through +K1, -K1, -K1 reaches -1.25 K1), Uplus/Uminus = ±K1 − K2·qd for the project's motors, and the payload
columns at the tip of the paper's arm (links 1 m), and torques that satisfy the arm's
dynamics with the payload mp_limit (and not with 0.5 kg less).
Usage: check_limit_csv.py PAYLOAD_CLI PROJECT OUTDIR"""
import json
import math
import os
import subprocess
import sys

cli, project, outdir = sys.argv[1:4]
os.makedirs(outdir, exist_ok=True)
limit_csv = os.path.join(outdir, "limit.csv")
solve_csv = os.path.join(outdir, "solve.csv")
samples = 801

run = subprocess.run([cli, "limit", project, "--trajectory-csv", limit_csv, "--samples", str(samples), "--json"],
                     capture_output=True, text=True, check=True)
result = json.loads(run.stdout)
mp = result["mp_limit"]
subprocess.run([cli, "solve", project, "--csv", solve_csv, "--samples", "5"], capture_output=True, check=True)

def read(path):
    with open(path) as f:
        lines = f.read().splitlines()
    return lines[0], [[float(c) for c in line.split(",")] for line in lines[1:]]

header, rows = read(limit_csv)
solve_header, _ = read(solve_csv)
failures = []
def check(ok, what):
    if not ok:
        failures.append(what)

check(header == solve_header, f"header differs from solve's: {header!r} vs {solve_header!r}")
cols = header.split(",")
col = {name.split(" ")[0]: k for k, name in enumerate(cols)}
check(len(rows) >= samples, f"{len(rows)} rows, expected at least {samples}")
check(all(rows[k + 1][0] > rows[k][0] for k in range(len(rows) - 1)), "times not increasing")
check(all(len(r) == len(cols) and all(math.isfinite(v) for v in r) for r in rows), "a row is short or not finite")

with open(project) as f:
    p = json.load(f)
deg = math.pi / 180.0
n = len(p["task"]["q0"])
for i in range(n):
    check(abs(rows[0][col[f"q{i+1}"]] - p["task"]["q0"][i] * deg) < 1e-8, f"q{i+1}(0) != q0")
    check(abs(rows[-1][col[f"q{i+1}"]] - p["task"]["qf"][i] * deg) < 1e-8, f"q{i+1}(tf) != qf")
    check(abs(rows[0][col[f"qd{i+1}"]]) < 1e-8 and abs(rows[-1][col[f"qd{i+1}"]]) < 1e-8, f"qd{i+1} not at rest")
check(abs(rows[-1][col["t"]] - p["task"]["tf"]) < 1e-12, "last t != tf")

motors = [p["motors"][f"joint{i+1}"] for i in range(n)]
outside = 0
for r in rows:
    beyond = False
    for i in range(n):
        K1 = motors[i]["stallTorque"]
        K2 = K1 / motors[i]["noLoadSpeed"]
        u, up, um, qd = (r[col[f"{k}{i+1}"]] for k in ("u", "Uplus", "Uminus", "qd"))
        beyond = beyond or not (um - 1e-3 * K1 <= u <= up + 1e-3 * K1)
        check(um - 0.3 * K1 <= u <= up + 0.3 * K1, f"t={r[0]}: u{i+1}={u} far outside [{um}, {up}]")
        check(abs(up - (K1 - K2 * qd)) < 1e-6 and abs(um - (-K1 - K2 * qd)) < 1e-6, f"t={r[0]}: U± not Eq. 24")
    outside += beyond
check(outside <= 0.15 * len(rows), f"{outside} of {len(rows)} rows have a torque outside [Uminus, Uplus]")

# The paper's arm: two 1 m links in the x-z plane (joint axes along -y), the payload at the tip.
for r in rows:
    q1, q2 = r[col["q1"]], r[col["q2"]]
    x = math.cos(q1) + math.cos(q1 + q2)
    z = math.sin(q1) + math.sin(q1 + q2)
    check(math.hypot(r[col["x"]] - x, r[col["z"]] - z) < 1e-6, f"t={r[0]}: payload ({r[col['x']]}, {r[col['z']]}) not at the tip ({x}, {z})")
# Payload consistent with mp_limit: the paper's arm in closed form (Table 1: links 2 kg, 1 m,
# centres at 0.5 m, I = 0.166 kg m^2; the payload a point mass at the tip): with q̈ from central
# differences of qd, D(q; mp) q̈ + C + G(q; mp) must give back u at mp = mp_limit, and not at
# mp_limit − 0.5 kg.
def torque(q1, q2, v1, v2, a1, a2, m):
    I, mm, lc, L, g = 0.166, 2.0, 0.5, 1.0, 9.81
    a = I + mm * lc * lc + (mm + m) * L * L
    b = I + mm * lc * lc + m * L * L
    h = (mm * lc + m * L) * L
    c2 = math.cos(q2)
    d11, d12, d22 = a + b + 2 * h * c2, b + h * c2, b
    hs = h * math.sin(q2)
    C1, C2 = -hs * (2 * v1 * v2 + v2 * v2), hs * v1 * v1
    G2 = g * (mm * lc + m * L) * math.cos(q1 + q2)
    G1 = g * (mm * lc + (mm + m) * L) * math.cos(q1) + G2
    return d11 * a1 + d12 * a2 + C1 + G1, d12 * a1 + d22 * a2 + C2 + G2

def median_residual(m):
    # median over the samples of the worse joint: exact at the collocation points, not in the
    # few intervals where a motor switches bound inside the interval
    residuals = []
    for k in range(1, len(rows) - 1):
        r = rows[k]
        # second-order three-point derivative on the non-uniform rows (the mesh's rows added)
        h1, h2 = r[0] - rows[k - 1][0], rows[k + 1][0] - r[0]  # s
        def d(name):
            fm, f0, fp = rows[k - 1][col[name]], r[col[name]], rows[k + 1][col[name]]
            return (h1 * h1 * fp - h2 * h2 * fm - (h1 * h1 - h2 * h2) * f0) / (h1 * h2 * (h1 + h2))
        a = [d(f"qd{i+1}") for i in range(2)]
        tau = torque(r[col["q1"]], r[col["q2"]], r[col["qd1"]], r[col["qd2"]], a[0], a[1], m)
        residuals.append(max(abs(tau[i] - r[col[f"u{i+1}"]]) / motors[i]["stallTorque"] for i in range(2)))
    residuals.sort()
    return residuals[len(residuals) // 2]

w, w_light = median_residual(mp), median_residual(mp - 0.5)
check(w < 1e-3, f"torques do not satisfy the dynamics at mp_limit {mp}: median residual {w:.2e} of the stall torque")
check(w_light > 0.01, f"torques fit mp_limit - 0.5 kg about as well ({w_light:.2e}) as mp_limit ({w:.2e})")
check(5.9 < mp < 6.1, f"mp_limit {mp} outside 5.9-6.1 kg (docs/tradeoff.md: 6.0026)")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures[:20]))
    sys.exit(1)
print(f"limit csv ok: {len(rows)} rows, mp_limit {mp}, median dynamics residual {w:.2e} of the stall torque (at mp - 0.5 kg: {w_light:.2e})")
