#!/usr/bin/python3
"""scipy peer of the maximum-payload search (Korayem & Nikoobin 2009, two-link case).

Benchmark peer and second method for the C++ product: the paper's indirect optimal-control
TPBVP (Eq. 19-20, 23-25) solved with scipy.integrate.solve_bvp, inside the maximum-payload
search of the paper's Fig. 1 (as described in /work/shared/seed/READING-NOTES.md).

State y (8 x m, m mesh nodes): [q1, q2, qd1, qd2, lam1_1, lam1_2, lam2_1, lam2_2]
  q     rad, q1 from the X axis towards +Z, q2 relative to link 1
  qd    rad/s
  lam1  costate of q, lam2 costate of qd (Eq. 31)

Derivatives of the dynamics in the costate equations are derived by hand (below, in
rhs()); the Jacobian handed to solve_bvp is the complex-step derivative of rhs(), computed
for all 8 directions in one vectorised call, so it is exact to rounding (not a finite
difference). --fd-jacobian switches to solve_bvp's own forward-difference Jacobian.

Run with /usr/bin/python3 (Debian python3-scipy 1.10). See tests/bench/README.md.
"""

import argparse
import json
import math
import sys
import time

import numpy as np
import scipy
from scipy.integrate import solve_bvp, solve_ivp

# Table 1 of the paper.
L1 = L2 = 1.0  # m
M1 = M2 = 2.0  # kg
I1 = I2 = 0.166  # kg·m², about each link's centre of mass
LC1 = LC2 = 0.5  # m, centre of mass at mid-link
GRAV = 9.81  # m/s², along -Z
TAU_S = 104.0  # N·m, stall torque (K1 of Eq. 24)
OMEGA_M = 5.6  # rad/s, no-load speed (K2 = tau_s/omega_m, Eq. 24)

# Eq. 28 (minus signs restored, see READING-NOTES.md).
Q0 = np.radians([60.0, -120.0])  # rad
QF = np.radians([120.0, -60.0])  # rad


class Problem:
    """The TPBVP of Eq. 19-20, 23-25 at one payload."""

    def __init__(self, mp, w1=0.0, w2=0.0, r=1e-5, tf=1.0):
        self.mp = float(mp)  # kg, point mass at the tip of link 2
        self.w1 = float(w1)  # W1 = w1·I
        self.w2 = float(w2)  # W2 = w2·I
        self.r = float(r)  # R = r·I
        self.tf = float(tf)  # s
        # Closed-form two-link coefficients (kg·m², kg·m).
        self.a = I1 + M1 * LC1**2 + (M2 + mp) * L1**2
        self.b = I2 + M2 * LC2**2 + mp * L2**2
        self.h = (M2 * LC2 + mp * L2) * L1
        self.A = M1 * LC1 + (M2 + mp) * L1  # kg·m, first moment seen by joint 1 (link-1 part)
        self.B = M2 * LC2 + mp * L2  # kg·m, first moment of link 2 + payload

    # ---- pieces shared by rhs() and the reporting -------------------------------------
    def _inverse_mass(self, q2):
        c2 = np.cos(q2)
        D11 = self.a + self.b + 2.0 * self.h * c2
        D12 = self.b + self.h * c2
        D22 = self.b
        det = D11 * D22 - D12 * D12
        return D22 / det, -D12 / det, D11 / det  # Z = D^-1 (Eq. 6), symmetric

    def control(self, y):
        """Eq. 23/33 with the bounds of Eq. 24: U = clip(-R^-1 Z^T lam2, U-, U+)."""
        q2, qd1, qd2, l21, l22 = y[1], y[2], y[3], y[6], y[7]
        Z11, Z12, Z22 = self._inverse_mass(q2)
        mu1 = Z11 * l21 + Z12 * l22  # Z^T lam2
        mu2 = Z12 * l21 + Z22 * l22
        k2 = TAU_S / OMEGA_M
        out = []
        for mu, qd in ((mu1, qd1), (mu2, qd2)):
            u_free = -mu / self.r  # N·m, Eq. 21
            u_plus = TAU_S - k2 * qd  # N·m, Eq. 24
            u_minus = -TAU_S - k2 * qd
            # Compare real parts so the clip also works under complex-step perturbation.
            u = np.where(np.real(u_free) > np.real(u_plus), u_plus,
                         np.where(np.real(u_free) < np.real(u_minus), u_minus, u_free))
            out.append(u)
        return out[0], out[1], mu1, mu2, Z11, Z12, Z22

    # ---- right-hand side, vectorised over any trailing shape --------------------------
    def rhs(self, t, y):
        q1, q2, qd1, qd2, l11, l12, l21, l22 = y
        h, B = self.h, self.B
        s1, c1 = np.sin(q1), np.cos(q1)
        s2, c2 = np.sin(q2), np.cos(q2)
        s12, c12 = np.sin(q1 + q2), np.cos(q1 + q2)
        U1, U2, mu1, mu2, Z11, Z12, Z22 = self.control(y)

        # D qdd + C + G = U (Eq. 1)
        C1 = -h * s2 * (2.0 * qd1 * qd2 + qd2 * qd2)  # N·m
        C2 = h * s2 * qd1 * qd1
        G2 = GRAV * B * c12  # N·m
        G1 = GRAV * self.A * c1 + G2
        r1, r2 = U1 - C1 - G1, U2 - C2 - G2
        f1 = Z11 * r1 + Z12 * r2  # rad/s², qdd = N + Z U (Eq. 5-6)
        f2 = Z12 * r1 + Z22 * r2

        # (d f / d q_k)^T lam2 at fixed U, with f = D^-1 (U - C - G):
        #   d f/d q_k = D^-1 v_k,  v_k = -(dD/dq_k) f - dC/dq_k - dG/dq_k,
        # so its product with lam2 is mu . v_k with mu = D^-1 lam2 (D symmetric).
        v11 = GRAV * (self.A * s1 + B * s12)  # k = 1: D and C do not depend on q1
        v12 = GRAV * B * s12
        v21 = h * s2 * (2.0 * f1 + f2) + h * c2 * (2.0 * qd1 * qd2 + qd2 * qd2) + GRAV * B * s12
        v22 = h * s2 * f1 - h * c2 * qd1 * qd1 + GRAV * B * s12
        dl11 = -self.w1 * q1 - (mu1 * v11 + mu2 * v12)  # Eq. 32, first line
        dl12 = -self.w1 * q2 - (mu1 * v21 + mu2 * v22)

        # (d N / d qd_k)^T lam2 = -mu . dC/dqd_k
        #   dC/dqd1 = [-2 h s2 qd2, 2 h s2 qd1],  dC/dqd2 = [-2 h s2 (qd1 + qd2), 0]
        dl21 = -self.w2 * qd1 - l11 + (mu1 * (-2.0 * h * s2 * qd2) + mu2 * (2.0 * h * s2 * qd1))
        dl22 = -self.w2 * qd2 - l12 + mu1 * (-2.0 * h * s2 * (qd1 + qd2))  # Eq. 32, second line

        return np.stack([qd1 * np.ones_like(q1), qd2 * np.ones_like(q1), f1, f2,
                         dl11, dl12, dl21, dl22])

    def jac(self, t, y):
        """df/dy (8 x 8 x m) by complex step, all 8 directions in one vectorised call."""
        step = 1e-30
        n, m = y.shape
        yc = np.repeat(y[:, None, :].astype(complex), n, axis=1)  # (8, 8, m), [:, j, :] = y + i·step·e_j
        yc[np.arange(n), np.arange(n), :] += 1j * step
        return np.imag(self.rhs(t, yc)) / step  # [i, j, k] = d f_i / d y_j at node k

    # ---- boundary conditions, Eq. 25/28 -----------------------------------------------
    @staticmethod
    def bc(ya, yb):
        return np.concatenate([ya[0:2] - Q0, ya[2:4], yb[0:2] - QF, yb[2:4]])

    @staticmethod
    def bc_jac(ya, yb):
        dya = np.zeros((8, 8))
        dyb = np.zeros((8, 8))
        dya[0:4, 0:4] = np.eye(4)
        dyb[4:8, 0:4] = np.eye(4)
        return dya, dyb


def terminal_error(yb):
    """Eq. 26 with Wp = Wv = I: ½‖q(tf) − qf‖² + ½‖q̇(tf) − q̇f‖²."""
    return 0.5 * float(np.sum((yb[0:2] - QF) ** 2)) + 0.5 * float(np.sum(yb[2:4] ** 2))


def cold_guess(tf, nodes, velocity):
    """Straight line in q between the endpoints, zero costates."""
    x = np.linspace(0.0, tf, nodes)
    y = np.zeros((8, nodes))
    s = x / tf
    y[0:2] = Q0[:, None] + (QF - Q0)[:, None] * s
    if velocity:
        y[2:4] = ((QF - Q0) / tf)[:, None]
    return x, y


def warm_mesh(res, cap):
    """Warm start from an accepted solution: its mesh and values (cap = 0), or, since
    solve_bvp never removes nodes, every k-th node of it so that at most cap remain."""
    if cap <= 0 or res.x.size <= cap:
        return res.x, res.y
    k = math.ceil((res.x.size - 1) / (cap - 1))
    idx = np.unique(np.append(np.arange(0, res.x.size, k), res.x.size - 1))
    return res.x[idx], res.y[:, idx]


def solve(problem, x, y, args):
    kw = dict(tol=args.tol, max_nodes=args.max_nodes, bc_jac=Problem.bc_jac)
    if not args.fd_jacobian:
        kw["fun_jac"] = problem.jac
    t0 = time.perf_counter()
    res = solve_bvp(problem.rhs, Problem.bc, x, y, **kw)
    dt = time.perf_counter() - t0
    err = terminal_error(res.y[:, -1])
    return res, err, dt


def jacobian_name(args):
    return "finite-difference" if args.fd_jacobian else "complex-step"


def max_payload(args):
    t_start = time.perf_counter()
    x, y = cold_guess(args.tf, args.nodes, args.guess_velocity)
    mp, step = args.mp_min, args.step
    accepted, solves, failed = [], 0, 0
    best = None

    # First the starting payload itself (cold start); the search needs one success.
    res, err, dt = solve(Problem(mp, w2=args.w2, tf=args.tf), x, y, args)
    solves += 1
    ok = res.success and err <= args.epsilon
    print(f"mp={mp:.4f} cold status={res.status} nodes={res.x.size} err={err:.2e} t={dt:.2f}s "
          f"{'ok' if ok else 'FAIL'}", file=sys.stderr)
    if not ok:
        failed += 1
    else:
        accepted.append(mp)
        best = res
        while step >= args.accuracy:
            trial = mp + step
            wx, wy = warm_mesh(best, args.warm_nodes)
            res, err, dt = solve(Problem(trial, w2=args.w2, tf=args.tf), wx, wy, args)
            solves += 1
            ok = res.success and err <= args.epsilon
            print(f"mp={trial:.4f} step={step:.4f} status={res.status} nodes={res.x.size} "
                  f"err={err:.2e} t={dt:.2f}s {'ok' if ok else 'FAIL'}", file=sys.stderr)
            if ok:
                mp = trial
                accepted.append(mp)
                best = res
            else:
                failed += 1
                step *= 0.5  # the "jump interval" loop k of Fig. 1
    elapsed = time.perf_counter() - t_start
    return {
        "mp_max": mp if accepted else None,
        "accepted": accepted,
        "time_s": elapsed,
        "solves": solves,
        "failed_solves": failed,
        "nodes_final": int(best.x.size) if best is not None else None,
        "jacobian": jacobian_name(args),
        "scipy_version": scipy.__version__,
        "w2": args.w2,
        "tol": args.tol,
        "max_nodes": args.max_nodes,
        "warm_nodes": args.warm_nodes,
        "tf": args.tf,
    }


def replay_error(problem, res):
    """Independent check of a solution: integrate the state equations (Eq. 19) forward
    from X(0) with lam2(t) taken from the solution's interpolant and the control law of
    Eq. 23-24 applied to the integrated state; return Eq. 26 at tf. (Shooting the full
    8-state system from lam(0) is useless here: with R = 1e-5 it diverges.)"""

    def f(t, s):
        yy = np.concatenate([s, res.sol(t)[4:8]])[:, None]
        return problem.rhs(t, yy)[0:4, 0]

    sim = solve_ivp(f, (0.0, problem.tf), res.y[0:4, 0], rtol=1e-10, atol=1e-12,
                    max_step=problem.tf / 1000.0)
    return terminal_error(sim.y[:, -1])


def solve_once(args):
    problem = Problem(args.solve_once, w2=args.w2, tf=args.tf)
    x, y = cold_guess(args.tf, args.nodes, args.guess_velocity)
    res, err, dt = solve(problem, x, y, args)
    ts = np.array([0.0, 0.25, 0.5, 0.75, 1.0]) * args.tf
    ys = res.sol(ts)
    U1, U2 = problem.control(ys)[0:2]
    tl = lambda a: [float(v) for v in a]
    out = {
        "mp": problem.mp,
        "status": int(res.status),
        "message": res.message,
        "success": bool(res.success),
        "nodes": int(res.x.size),
        "niter": int(res.niter),
        "max_rms_residual": float(np.max(res.rms_residuals)),
        "time_s": dt,
        "terminal_error": err,
        "replay_terminal_error": replay_error(problem, res) if res.success else None,
        "lambda0": tl(res.y[4:8, 0]),  # [lam1_1, lam1_2, lam2_1, lam2_2] at t = 0
        "lambda_t": [tl(ys[k]) for k in range(4, 8)],  # [costate][sample]
        "t": tl(ts),
        "u_t": [tl(U1), tl(U2)],  # N·m, [joint][sample]
        "q_t": [tl(ys[0]), tl(ys[1])],  # rad
        "qd_t": [tl(ys[2]), tl(ys[3])],  # rad/s
        "jacobian": jacobian_name(args),
        "scipy_version": scipy.__version__,
        "w2": args.w2,
    }
    return out


def self_check():
    """Hand-derived costate terms vs complex-step of the Hamiltonian; complex-step Jacobian
    vs central differences. Prints the worst relative deviations."""
    rng = np.random.default_rng(1)
    p = Problem(3.0, w1=0.1, w2=0.05)
    m = 7
    y = rng.normal(size=(8, m))
    y[6:8] *= 2e-3  # keep part of the nodes unsaturated, part saturated
    U1, U2 = p.control(y)[0:2]

    def hamiltonian(yc):  # H with U frozen at its value for y (Eq. 12)
        q1, q2, qd1, qd2, l11, l12, l21, l22 = yc
        Z11, Z12, Z22 = p._inverse_mass(q2)
        c2, s2 = np.cos(q2), np.sin(q2)
        C1 = -p.h * s2 * (2 * qd1 * qd2 + qd2 * qd2)
        C2 = p.h * s2 * qd1 * qd1
        G2 = GRAV * p.B * np.cos(q1 + q2)
        G1 = GRAV * p.A * np.cos(q1) + G2
        f1 = Z11 * (U1 - C1 - G1) + Z12 * (U2 - C2 - G2)
        f2 = Z12 * (U1 - C1 - G1) + Z22 * (U2 - C2 - G2)
        L = 0.5 * p.w1 * (q1**2 + q2**2) + 0.5 * p.w2 * (qd1**2 + qd2**2) + 0.5 * p.r * (U1**2 + U2**2)
        return L + l11 * qd1 + l12 * qd2 + l21 * f1 + l22 * f2

    dH = np.zeros((4, m))
    for j in range(4):
        yc = y.astype(complex)
        yc[j] += 1j * 1e-30
        dH[j] = np.imag(hamiltonian(yc)) / 1e-30
    f = p.rhs(0.0, y)
    costate_dev = np.max(np.abs(f[4:8] + dH) / (1e-12 + np.abs(dH)))

    J = p.jac(0.0, y)
    Jfd = np.zeros_like(J)
    for j in range(8):
        e = np.zeros((8, 1))
        e[j] = 1e-7 * max(1.0, float(np.max(np.abs(y[j]))))
        Jfd[:, j, :] = (p.rhs(0.0, y + e) - p.rhs(0.0, y - e)) / (2 * e[j])
    jac_dev = np.max(np.abs(J - Jfd)) / np.max(np.abs(J))
    return {"costate_vs_minus_dH_dX_rel": float(costate_dev), "jacobian_vs_central_diff": float(jac_dev)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="one JSON object on stdout")
    ap.add_argument("--w2", type=float, default=0.0, help="W2 = w2·I (default 0)")
    ap.add_argument("--tol", type=float, default=1e-3, help="solve_bvp tol (default 1e-3)")
    ap.add_argument("--max-nodes", type=int, default=2000, help="solve_bvp node cap (default 2000)")
    ap.add_argument("--nodes", type=int, default=50, help="initial mesh nodes (default 50)")
    ap.add_argument("--mp-min", type=float, default=0.0, help="starting payload, kg (default 0)")
    ap.add_argument("--step", type=float, default=0.5, help="initial payload step, kg (default 0.5)")
    ap.add_argument("--accuracy", type=float, default=0.01, help="e: stop when step < e, kg (default 0.01)")
    ap.add_argument("--epsilon", type=float, default=1e-3, help="Eq. 26 terminal-error bound (default 1e-3)")
    ap.add_argument("--warm-nodes", type=int, default=0,
                    help="thin each warm start to at most this many nodes (default 0 = full mesh)")
    ap.add_argument("--tf", type=float, default=1.0, help="final time, s (default 1)")
    ap.add_argument("--fd-jacobian", action="store_true", help="use solve_bvp's finite-difference Jacobian")
    ap.add_argument("--guess-velocity", action="store_true",
                    help="cold start with qd = constant velocity of the line (default qd = 0)")
    ap.add_argument("--solve-once", type=float, metavar="MP", help="single cold solve at payload MP, kg")
    ap.add_argument("--self-check", action="store_true", help="check the derivatives and exit")
    args = ap.parse_args()

    if args.self_check:
        out = self_check()
    elif args.solve_once is not None:
        out = solve_once(args)
    else:
        out = max_payload(args)
    if args.json or args.self_check:
        print(json.dumps(out))
    else:
        for k, v in out.items():
            print(f"{k}: {v}")


if __name__ == "__main__":
    main()
