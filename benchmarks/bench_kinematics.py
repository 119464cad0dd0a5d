"""Benchmark: whole-hand actuators_to_joints throughput vs numerical loop closure (scipy root).

Run: ``python benchmarks/bench_kinematics.py [--n 1000000] [--baseline-n 300] [--json]``.
Both measurements are taken in the same run, on one core (BLAS threads pinned to 1), and the
speed is reported as a ratio to the baseline. Targets (issue 2): >= 1,000,000 configurations/s,
>= 1000x the root-finding baseline, round-trip error <= 1e-9 rad. The absolute rate depends on
the host (this 2-core VM gives 0.67-0.92 M/s run to run), so the run also times the map's
transcendental calls alone (``libm_floor``) and reports the share of its time they take.

The planners (``plan pad``, ``hand opposition``, ``hand kapandji``) evaluate one configuration
at a time inside least squares, so the run also times one-configuration forward kinematics
(all 20 joint rotations in one vectorised step, against the joint-by-joint loop it replaced,
which is kept here as the baseline; the poses must agree to the bit, so no planner's result
moves).
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
from scipy.optimize import root  # noqa: E402

from dexgrasp.kinematics import HandKinematics  # noqa: E402
from dexgrasp.kinematics._common import wrap  # noqa: E402
from dexgrasp.kinematics.hand import (  # noqa: E402
    _A,
    _ABD_A,
    _MCP_A,
    _PIP_A,
    _WORM,
)

LONG = ("index", "middle", "ring", "little")


def numerical_actuators_to_joints(kin: HandKinematics, a: np.ndarray) -> np.ndarray:
    """The same 16 -> 20 map, every loop closure solved by ``scipy.optimize.root`` (hybr).

    Unknowns per configuration: for each finger (theta_b, theta_c) of the planar loop,
    (theta_p, theta_d) of the crossed loop and theta of the spherical constraint, plus the
    thumb's planar loop; started from the open pose, as a generic numerical solver would.
    """
    pf, pt, cf, sf = kin.abd_linkage, kin.thumb_abd_linkage, kin.pip_linkage, kin.mcp_linkage
    q = np.zeros(20)

    def planar(link, s_angle):
        ts = link.theta_s0 + s_angle

        def f(x):
            tb, tc = x
            return [link.l_s * np.cos(ts) + link.l_c * np.cos(tc) + link.l_b * np.cos(tb)
                    - link.x_b,
                    link.l_s * np.sin(ts) + link.l_c * np.sin(tc) + link.l_b * np.sin(tb)
                    - link.y_b]
        tb0 = link._ref
        tc0 = np.arctan2(link.y_b - link.l_b * np.sin(tb0) - link.l_s * np.sin(link.theta_s0),
                         link.x_b - link.l_b * np.cos(tb0) - link.l_s * np.cos(link.theta_s0))
        sol = root(f, [tb0, tc0], method="hybr", tol=1e-13)
        return link.sign * wrap(sol.x[0] - tb0)

    def crossed(m_angle):
        tm = cf.theta_m0 + m_angle
        tp0, td0, s_p, s_d = cf._ref

        def f(x):
            tp, td = x
            return [cf.l_j * np.cos(tp) - cf.l_m * np.cos(tm) - cf.l_d * np.cos(td),
                    cf.l_j * np.sin(tp) - cf.l_p - cf.l_m * np.sin(tm) - cf.l_d * np.sin(td)]
        sol = root(f, [tp0, td0], method="hybr", tol=1e-13)
        return s_p * wrap(sol.x[0] - tp0), s_d * wrap(sol.x[1] - td0)

    def spherical(m_angle, phi):
        # started on the linear estimate (60 deg over the stroke), else it finds the other branch
        guess = m_angle * (np.pi / 3) / sf.stroke
        sol = root(lambda t: [sf.residual(m_angle, t[0], phi)], [guess], method="hybr",
                   tol=1e-13)
        return wrap(sol.x[0])

    out = np.empty((a.shape[0], 20))
    J = {n: i for i, n in enumerate(kin.JOINT_NAMES)}
    for n, row in enumerate(a):
        for k, f in enumerate(LONG):
            abd = planar(pf, row[_ABD_A[k]]) * kin._abd_sign[k]
            q[J[f"{f}_mcp_abd"]] = abd
            q[J[f"{f}_mcp_flex"]] = spherical(row[_MCP_A[k]], abd)
            q[J[f"{f}_pip"]], q[J[f"{f}_dip"]] = crossed(row[_PIP_A[k]])
        q[J["thumb_cmc_abd"]] = planar(pt, row[_A["thumb_abd"]])
        for ia, jq in _WORM:
            q[jq] = row[ia]
        out[n] = q
    return out


def best_time(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def loop_forward(chain, q) -> dict:
    """The joint-by-joint forward kinematics :meth:`HandChain.forward` used before it
    vectorised the joint rotations (the benchmark's baseline)."""
    from dexgrasp.kinematics.chain import _axis_angle
    poses = {"palm": np.eye(4)}
    for j, col in zip(chain.joints, chain._index, strict=True):
        T = j.origin.copy()
        T[:3, :3] = j.origin[:3, :3] @ _axis_angle(j.axis, q[col])
        poses[j.child] = poses[j.parent] @ T
    for t in chain.tips:
        poses[t.name] = poses[t.parent] @ t.origin
    return poses


def libm_floor(n: int, seed: int) -> float:
    """Seconds for the transcendental calls alone that ``actuators_to_joints`` makes for ``n``
    configurations (17 ``arctan2`` and 13 angles' ``sin`` and ``cos`` each: 4 + 1 planar
    abduction, 4 spherical, 8 crossed; 13 cranks), in the same 4096-row blocks, on random
    angles: the floor no closed form of these linkages can go under on this machine's numpy.
    Measured in the same run, so the ratio to it does not move with the host's speed."""
    from dexgrasp.kinematics.hand import _CHUNK
    rng = np.random.default_rng(seed)
    x = rng.uniform(-1.0, 1.0, (_CHUNK, 17))
    y = rng.uniform(-1.0, 1.0, (_CHUNK, 17))
    t = rng.uniform(-1.0, 1.0, (_CHUNK, 13))

    def run():
        for _ in range(0, n, _CHUNK):
            np.arctan2(x, y)
            np.sin(t)
            np.cos(t)
    return best_time(run, 3)


def single_config(kin, seed: int, n: int = 300) -> dict:
    """Per-call time [us] of one-configuration FK, vectorised and joint by joint."""
    A = kin.sample_actuators(n, seed=seed)
    Q = kin.actuators_to_joints(A, check=False)
    fk_new = best_time(lambda: [kin.chain.forward(q) for q in Q], 3) / n
    fk_old = best_time(lambda: [loop_forward(kin.chain, q) for q in Q], 3) / n
    same_bits = all(np.array_equal(kin.chain.forward(q)[k], v)
                    for q in Q[:50] for k, v in loop_forward(kin.chain, q).items())
    return {"fk_us": fk_new * 1e6, "fk_loop_us": fk_old * 1e6, "fk_ratio": fk_old / fk_new,
            "fk_bit_identical": bool(same_bits), "n": n}


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1_000_000, help="configurations, closed form")
    ap.add_argument("--baseline-n", type=int, default=300, help="configurations, scipy root")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)

    kin = HandKinematics.default()
    a = kin.sample_actuators(args.n, seed=args.seed)
    kin.actuators_to_joints(a[:1000], check=False)  # warm up
    t_closed = best_time(lambda: kin.actuators_to_joints(a, check=False), 5)
    rate = args.n / t_closed

    ab = a[: args.baseline_n]
    t_root = best_time(lambda: numerical_actuators_to_joints(kin, ab), 1)
    rate_root = args.baseline_n / t_root
    agree = float(np.max(np.abs(numerical_actuators_to_joints(kin, ab[:50])
                                - kin.actuators_to_joints(ab[:50]))))

    q = kin.actuators_to_joints(a)
    rt = float(np.max(np.abs(kin.joints_to_actuators(q) - a)))
    one = single_config(kin, args.seed)
    t_floor = libm_floor(args.n, args.seed)
    res = {
        "libm_floor_configs_per_s": args.n / t_floor,
        "share_of_time_in_libm": t_floor / t_closed,
        "single_config": one,
        "configs_per_s_closed_form": rate,
        "configs_per_s_scipy_root": rate_root,
        "speed_ratio": rate / rate_root,
        "round_trip_max_error_rad": rt,
        "closed_vs_root_max_diff_rad": agree,
        "n": args.n, "baseline_n": args.baseline_n, "seed": args.seed,
        "targets": {"configs_per_s": 1e6, "speed_ratio": 1000, "round_trip_rad": 1e-9},
    }
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print(f"actuators_to_joints, closed form : {rate:14,.0f} configs/s  (n = {args.n:,})")
        print(f"same map, scipy.optimize.root    : {rate_root:14,.1f} configs/s  "
              f"(n = {args.baseline_n})")
        print(f"speed ratio                      : {rate / rate_root:14,.0f} x")
        print(f"its arctan2/sin/cos calls alone  : {args.n / t_floor:14,.0f} configs/s  "
              f"({100 * t_floor / t_closed:.0f} % of its time)")
        print(f"FK/IK round-trip max error       : {rt:14.3e} rad")
        print(f"closed form vs root, max diff    : {agree:14.3e} rad")
        print(f"one-configuration FK             : {one['fk_us']:10.1f} us, joint loop "
              f"{one['fk_loop_us']:.1f} us: {one['fk_ratio']:.2f} x "
              f"(bit-identical: {one['fk_bit_identical']})")
    return res


if __name__ == "__main__":
    main()
