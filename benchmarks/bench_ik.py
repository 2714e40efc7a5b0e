"""ikteach against ik.js (the page's solver, under Node), ikpy, a Pinocchio CLIK loop and
robotics-toolbox-python, side by side in one run.

    /work/venv/bin/pip install -e '.[bench]'      # ikpy, pin, roboticstoolbox-python
    python benchmarks/bench_ik.py [--n 200] [--quick]

``ik.js`` runs under ``node`` (when it is on the PATH) on the same chain (``ikteach.page_model``),
targets, start pose and tolerance; its times are medians of single solves timed inside Node
(``process.hrtime``, after a warm-up), and its poses are compared with ``ikteach.solve``'s.

The problem (issue 3): a 12-DOF human arm, 4 bones of lengths 0.18, 0.30, 0.25, 0.08 m, each joint
``rx ry rz`` (ASF order: ``M = Rz Ry Rx``, i.e. in the parent's frame rotate about z, then y, then
x, then the bone along +x). Every library gets the same chain built in its own API, the same
targets (FK of random poses, uniform in [-π, π]), the same start pose (0.1 rad everywhere:
slightly bent) and the same stop test ``|e| < 1e-4 · reach`` (rtb: ``E = ½|e|² < ½ (1e-4 reach)²``,
its own position-only mask). Success is judged afterwards by FK of the returned pose, not by each
library's flag. Times are wall-clock medians of single calls (``time.perf_counter``).
Sections: single solves, the bundled skeleton's rclavicle → rhand, batch, unreachable targets,
scaling with the number of DOF.
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import subprocess
import time
import warnings
from pathlib import Path

import numpy as np

import ikteach as ik
from ikteach.kinematics.kernel import ChainKinematics

LENGTHS = (0.18, 0.30, 0.25, 0.08)
REACH = sum(LENGTHS)
TOL = 1e-4 * REACH
Q0_IK = np.full(12, 0.1)  # ikteach order per bone: rx, ry, rz


def to_zyx(q_xyz: np.ndarray) -> np.ndarray:
    """ikteach's (rx, ry, rz) per bone -> the (z, y, x) joint order the other libraries use."""
    return np.asarray(q_xyz).reshape(4, 3)[:, ::-1].reshape(12)


def from_zyx(q_zyx: np.ndarray) -> np.ndarray:
    return np.asarray(q_zyx).reshape(4, 3)[:, ::-1].reshape(12)


def med_ms(ts) -> float:
    return 1e3 * float(np.median(ts))


def timed(f, *a, **k):
    t0 = time.perf_counter()
    out = f(*a, **k)
    return out, time.perf_counter() - t0


# -- the chain in each library -----------------------------------------------------------------

def ikteach_arm():
    sk = ik.serial_chain(LENGTHS, dofs=[("rx", "ry", "rz")] * 4)
    return sk, ik.Chain(sk, end="link4")


def rtb_arm():
    import roboticstoolbox as rtb
    ets = rtb.ETS()
    for L in LENGTHS:
        ets = ets * rtb.ET.Rz() * rtb.ET.Ry() * rtb.ET.Rx() * rtb.ET.tx(L)
    return ets


def ikpy_arm():
    from ikpy.chain import Chain
    from ikpy.link import OriginLink, URDFLink
    links = [OriginLink()]
    prev = 0.0
    for b, L in enumerate(LENGTHS):
        for k, axis in enumerate(([0, 0, 1], [0, 1, 0], [1, 0, 0])):
            links.append(URDFLink(name=f"b{b}{'zyx'[k]}", origin_translation=np.array([prev if k == 0 else 0.0, 0, 0]),
                                  origin_orientation=np.zeros(3), rotation=np.array(axis, dtype=float),
                                  use_symbolic_matrix=False))
        prev = L
    links.append(URDFLink(name="tip", origin_translation=np.array([prev, 0, 0]), origin_orientation=np.zeros(3),
                          joint_type="fixed", use_symbolic_matrix=False))
    mask = [False] + [True] * 12 + [False]
    return Chain(links, active_links_mask=mask)


def pin_arm():
    import pinocchio as pin
    model = pin.Model()
    parent = 0
    place = pin.SE3.Identity()
    for b, L in enumerate(LENGTHS):
        for k, J in enumerate((pin.JointModelRZ(), pin.JointModelRY(), pin.JointModelRX())):
            parent = model.addJoint(parent, J, place, f"b{b}{'zyx'[k]}")
            place = pin.SE3.Identity()
        place = pin.SE3(np.eye(3), np.array([L, 0.0, 0.0]))
    fid = model.addFrame(pin.Frame("tip", parent, 0, place, pin.FrameType.OP_FRAME))
    return model, model.createData(), fid


def pin_clik(pin, model, data, fid, target, q0, tol, it_max=200, damp=1e-6):
    """The classic CLIK loop (Pinocchio's examples), position only: damped Gauss–Newton."""
    q = q0.copy()
    for i in range(it_max):
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacement(model, data, fid)
        err = data.oMf[fid].translation - target
        if np.linalg.norm(err) < tol:
            return q, True, i
        J = pin.computeFrameJacobian(model, data, q, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)[:3]
        v = -J.T @ np.linalg.solve(J @ J.T + damp * np.eye(3), err)
        q = pin.integrate(model, q, v)
    return q, False, it_max


# -- ik.js under Node ----------------------------------------------------------------------------

IK_JS = Path(__file__).resolve().parents[1] / "ikteach" / "viz" / "static" / "ik.js"
NODE_RUNNER = Path(__file__).resolve().parent / "ik_node.mjs"


def run_ikjs(model: dict, problems: list[dict], repeat: int = 5) -> dict | None:
    """``benchmarks/ik_node.mjs`` on ``problems``: ``{results, ms}``, or ``None`` without node."""
    node = shutil.which("node")
    if node is None:
        print("  node not found: ik.js not measured")
        return None
    # the warm-up: at least 2,000 solves (V8 optimises a function after enough calls; 3 passes over
    # --quick's 40 targets left part of ik.js unoptimised, and measured it at 0.25 ms a solve, not 0.05)
    warmup = max(3, math.ceil(2000 / max(1, len(problems))))
    doc = json.dumps({"ik": str(IK_JS), "model": model, "problems": problems, "repeat": repeat, "warmup": warmup})
    out = subprocess.run([node, str(NODE_RUNNER)], input=doc, capture_output=True, text=True, check=True,
                         timeout=1200)
    return json.loads(out.stdout)


def ikjs_single(sk, ch, T, fk) -> dict:
    """ik.js lm and dls on the 12-DOF arm: ``{name: (seconds per solve, success, note)}``."""
    model = ik.page_model(ch, Q0_IK)
    rows = {}
    for method in ("lm", "dls"):
        got = run_ikjs(model, [{"target": t.tolist(), "options": {"method": method, "tol": TOL, "max_iter": 200}}
                               for t in T])
        if got is None:
            return rows
        dev, same = 0.0, 0
        for t, r in zip(T, got["results"], strict=True):
            py = ik.solve(sk, Q0_IK, t, ch, method=method, tol=TOL, max_iter=200)
            same += py.reason == r["reason"] and py.iterations == r["iterations"]
            dev = max(dev, float(np.abs(np.asarray(r["theta"]) - py.theta).max()))
        ok = [np.linalg.norm(fk(np.asarray(r["theta"])) - t) < TOL for t, r in zip(T, got["results"], strict=True)]
        note = (f"node {got['node']}; same reason and iterations as Python {same}/{len(T)}, "
                f"max pose difference {dev:.1e} rad")
        rows[f"ik.js {method} (node)"] = ([m / 1e3 for m in got["ms"]], ok, note)
    return rows


# -- sections ------------------------------------------------------------------------------------

def section_single(n: int, n_ikpy: int, seed: int = 0) -> dict:
    sk, ch = ikteach_arm()
    rng = np.random.default_rng(seed)
    Qs = rng.uniform(-np.pi, np.pi, (n, 12))
    kin = ChainKinematics(ch, np.zeros(12))
    T = kin.evaluate_many(Qs, jac=False)[0][:, 0]
    fk = lambda q: ik.effector_points(sk, q, ch)[0]  # noqa: E731  (ikteach order)
    rows = {}

    def report(name, ts, ok, extra=""):
        rows[name] = (med_ms(ts), 100.0 * np.mean(ok))
        print(f"  {name:<34s} median {med_ms(ts):8.4f} ms   success {100 * np.mean(ok):5.1f} %  {extra}")

    # sanity: the other libraries' chains have ikteach's forward kinematics
    q_test = rng.uniform(-np.pi, np.pi, 12)
    checks = {}

    # ikteach
    for method in ("lm", "dls"):
        ik.solve(sk, Q0_IK, T[0], ch, method=method, tol=TOL)  # warm-up
        ts, ok, its = [], [], []
        for t in T:
            r, dt = timed(ik.solve, sk, Q0_IK, t, ch, method=method, tol=TOL, max_iter=200)
            ts.append(dt)
            ok.append(np.linalg.norm(fk(r.pose.theta) - t) < TOL)
            its.append(r.iterations)
        report(f"ikteach solve {method}", ts, ok, f"median {np.median(its):g} iterations")

    node_rows = ikjs_single(sk, ch, T, fk)
    for name, (ts, ok, extra) in node_rows.items():
        report(name, ts, ok, extra)

    try:
        import roboticstoolbox  # noqa: F401
        ets = rtb_arm()
        checks["rtb"] = np.linalg.norm(ets.fkine(to_zyx(q_test)).t - fk(q_test))
        mask = np.array([1, 1, 1, 0, 0, 0], dtype=float)
        rtb_tol = 0.5 * TOL ** 2
        q0 = to_zyx(Q0_IK)
        for label, fn in (("rtb C++ ik_LM", "ik_LM"), ("rtb Python ikine_LM", "ikine_LM")):
            ts, ok = [], []
            m = n if fn == "ik_LM" else max(20, n // 4)
            for t in T[:m]:
                Tep = np.eye(4)
                Tep[:3, 3] = t
                f = getattr(ets, fn)
                sol, dt = timed(f, Tep, q0=q0, tol=rtb_tol, mask=mask, joint_limits=False)
                q = sol[0] if isinstance(sol, tuple) else sol.q
                ts.append(dt)
                ok.append(np.linalg.norm(fk(from_zyx(q)) - t) < TOL)
            report(label, ts, ok)
    except ImportError as exc:
        print(f"  robotics-toolbox-python not available: {exc}")

    try:
        import pinocchio as pin
        model, data, fid = pin_arm()
        pin.framesForwardKinematics(model, data, to_zyx(q_test))
        checks["pinocchio"] = np.linalg.norm(data.oMf[fid].translation - fk(q_test))
        ts, ok = [], []
        q0 = to_zyx(Q0_IK)
        for t in T:
            (q, _, _), dt = timed(pin_clik, pin, model, data, fid, t, q0, TOL)
            ts.append(dt)
            ok.append(np.linalg.norm(fk(from_zyx(q)) - t) < TOL)
        report("Pinocchio CLIK loop (Python)", ts, ok)
    except ImportError as exc:
        print(f"  pinocchio not available: {exc}")

    try:
        chain = ikpy_arm()
        full = lambda q: np.concatenate([[0.0], to_zyx(q), [0.0]])  # noqa: E731
        checks["ikpy"] = np.linalg.norm(chain.forward_kinematics(full(q_test))[:3, 3] - fk(q_test))
        ts, ok = [], []
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            for t in T[:n_ikpy]:
                q, dt = timed(chain.inverse_kinematics, t, initial_position=full(Q0_IK))
                ts.append(dt)
                ok.append(np.linalg.norm(fk(from_zyx(q[1:13])) - t) < TOL)
        report(f"ikpy (first {n_ikpy} targets)", ts, ok)
    except ImportError as exc:
        print(f"  ikpy not available: {exc}")
    print("  FK agreement with ikteach (m): " + ", ".join(f"{k} {v:.1e}" for k, v in checks.items()))
    base = rows["ikteach solve lm"][0]
    for k, (ms, _) in rows.items():
        if not k.startswith("ikteach"):
            print(f"  ratio {k} / ikteach lm: {ms / base:8.2f}x")
    if "ik.js lm (node)" in rows and "rtb C++ ik_LM" in rows:
        print(f"  ratio ik.js lm (node) / rtb C++ ik_LM: {rows['ik.js lm (node)'][0] / rows['rtb C++ ik_LM'][0]:8.2f}x")
    return rows


def section_bundled(n: int, seed: int = 1) -> None:
    sk, motion = ik.load_default()
    pose = motion.pose(0)
    ch = ik.Chain(sk, start="rclavicle", end="rhand")
    kin = ChainKinematics(ch, pose.theta)
    rng = np.random.default_rng(seed)
    Q = pose.theta[ch.dof] + rng.uniform(-1.0, 1.0, (n, ch.n_dof))
    T = kin.evaluate_many(Q, jac=False)[0][:, 0]
    tol = 1e-4 * ch.reach
    ik.solve(sk, pose, T[0], ch, method="lm", tol=tol)
    ts, ok, its = [], [], []
    for t in T:
        r, dt = timed(ik.solve, sk, pose, t, ch, method="lm", tol=tol)
        ts.append(dt)
        ok.append(r.success)
        its.append(r.iterations)
    print(f"  bundled {ch}: lm median {med_ms(ts):.4f} ms, success {100 * np.mean(ok):.1f} %, "
          f"median {np.median(its):g} iterations (reach {ch.reach:.3g}, tol {tol:.2g})")


def section_batch(n: int = 10000, seed: int = 2) -> None:
    sk, ch = ikteach_arm()
    kin = ChainKinematics(ch, np.zeros(12))
    T = kin.evaluate_many(np.random.default_rng(seed).uniform(-np.pi, np.pi, (n, 12)), jac=False)[0][:, 0]
    for method in ("lm", "dls"):
        ik.solve_batch(sk, Q0_IK, T[:100], ch, method=method, tol=TOL)
        res, dt = timed(ik.solve_batch, sk, Q0_IK, T, ch, method=method, tol=TOL)
        print(f"  solve_batch {method}: {n} targets in {dt:.3f} s ({1e6 * dt / n:.1f} us per target), "
              f"success {100 * res.success_rate:.2f} %, max {res.iterations.max()} iterations")


def section_unreachable(n: int, seed: int = 3) -> None:
    sk, ch = ikteach_arm()
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    dist = rng.uniform(1.1, 3.0, n) * REACH
    T = d * dist[:, None]  # the first pivot is the origin
    fk = lambda q: ik.effector_points(sk, q, ch)[0]  # noqa: E731

    def report(name, ts, ends):
        excess = (np.linalg.norm(np.array(ends) - T[:len(ends)], axis=1) - (dist[:len(ends)] - REACH)) / REACH
        print(f"  {name:<30s} median {med_ms(ts):8.4f} ms   finite {np.all(np.isfinite(ends))}   "
              f"excess over |t-p0|-reach: median {np.median(excess):.4f}, max {excess.max():.4f} reach")

    for method, kw in (("lm", {}), ("lm_chan", {}), ("dls", {}), ("pinv", {}), ("sdls", {})):
        ts, ends, reasons = [], [], set()
        for t in T:
            r, dt = timed(ik.solve, sk, Q0_IK, t, ch, method=method, tol=TOL, max_iter=1000, **kw)
            ts.append(dt)
            ends.append(fk(r.pose.theta))
            reasons.add(r.reason)
        report(f"ikteach {method} {sorted(reasons)}", ts, ends)
    res, dt = timed(ik.solve_batch, sk, Q0_IK, T, ch, method="lm", tol=TOL)
    ends = ik.forward_kinematics(sk, res.full_theta()).end[:, -1]
    report(f"ikteach solve_batch lm ({1e3 * dt / n:.3f} ms/target)", [dt / n], ends)
    try:
        ets = rtb_arm()
        mask = np.array([1, 1, 1, 0, 0, 0], dtype=float)
        for label, fn in (("rtb C++ ik_LM", "ik_LM"), ("rtb Python ikine_LM", "ikine_LM")):
            ts, ends = [], []
            for t in T[: (n if fn == "ik_LM" else max(10, n // 5))]:
                Tep = np.eye(4)
                Tep[:3, 3] = t
                sol, dt = timed(getattr(ets, fn), Tep, q0=to_zyx(Q0_IK), tol=0.5 * TOL ** 2, mask=mask,
                                joint_limits=False)
                q = sol[0] if isinstance(sol, tuple) else sol.q
                ts.append(dt)
                ends.append(fk(from_zyx(q)))
            report(label, ts, ends)
    except ImportError:
        pass
    try:
        import pinocchio as pin
        model, data, fid = pin_arm()
        ts, ends = [], []
        for t in T:
            (q, _, _), dt = timed(pin_clik, pin, model, data, fid, t, to_zyx(Q0_IK), TOL)
            ts.append(dt)
            ends.append(fk(from_zyx(q)))
        report("Pinocchio CLIK (200 it)", ts, ends)
    except ImportError:
        pass
    try:
        chain = ikpy_arm()
        full = np.concatenate([[0.0], to_zyx(Q0_IK), [0.0]])
        ts, ends = [], []
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            for t in T[: max(10, n // 5)]:
                q, dt = timed(chain.inverse_kinematics, t, initial_position=full)
                ts.append(dt)
                ends.append(fk(from_zyx(q[1:13])))
        report("ikpy", ts, ends)
    except ImportError:
        pass


def section_scaling(sizes=(10, 30, 100, 300), n: int = 100, seed: int = 4) -> None:
    per_iter = []
    for n_dof in sizes:
        axes = ("rz", "ry", "rx")
        sk = ik.serial_chain([1.0 / n_dof] * n_dof, dofs=[(axes[i % 3],) for i in range(n_dof)])
        ch = ik.Chain(sk, end=f"link{n_dof}")
        kin = ChainKinematics(ch, np.zeros(n_dof))
        rng = np.random.default_rng(seed)
        T = kin.evaluate_many(rng.uniform(-0.5, 0.5, (n, n_dof)), jac=False)[0][:, 0]
        q0 = np.full(n_dof, 0.1 / math.sqrt(n_dof / 12))
        tol = 1e-4 * ch.reach
        ts, its, ok = [], [], []
        for t in T:
            r, dt = timed(ik.solve, sk, q0, t, ch, method="lm", tol=tol, max_iter=200)
            ts.append(dt)
            its.append(r.iterations)
            ok.append(r.success)
        # cost of one iteration: time of a fixed number of iterations (max_iter, no stop) / iterations
        probe = []
        for t in T[:20]:
            r, dt = timed(ik.solve, sk, q0, t, ch, method="lm", tol=1e-300, max_iter=30, patience=None)
            probe.append((dt, r.iterations))
        r0, dt0 = timed(ik.solve, sk, q0, T[0], ch, method="lm", tol=1e-300, max_iter=0)
        it_cost = np.median([(dt - dt0) / max(k, 1) for dt, k in probe])
        per_iter.append(it_cost)
        print(f"  {n_dof:4d} DOF: lm success {100 * np.mean(ok):5.1f} %, median {med_ms(ts):7.3f} ms, "
              f"median {np.median(its):g} iterations, {1e6 * it_cost:8.1f} us per iteration")
    slope = np.polyfit(np.log(sizes), np.log(per_iter), 1)[0]
    print(f"  fitted exponent of cost per iteration vs DOF: {slope:.2f} (1 = linear)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=200, help="targets per single-solve section")
    ap.add_argument("--ikpy", type=int, default=40, help="targets for ikpy (about 50 ms each)")
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    if a.quick:
        a.n, a.ikpy = 40, 5
    import platform
    print(f"Python {platform.python_version()}, NumPy {np.__version__}, ikteach {ik.__version__}")
    print(f"\n12-DOF arm, tol {TOL:.2e} m, {a.n} FK targets")
    section_single(a.n, a.ikpy)
    print("\nbundled skeleton")
    section_bundled(a.n)
    print("\nbatch")
    section_batch(10000 if not a.quick else 1000)
    print(f"\nunreachable targets (1.1-3 x reach from the first pivot), {a.n // 2} targets")
    section_unreachable(a.n // 2)
    print("\nscaling (serial chains, one DOF per bone, lm)")
    section_scaling(n=a.n // 2)


if __name__ == "__main__":
    main()
