"""Each Δθ rule equals its formula written out here, on random and rank-deficient J (Buss 2004,
Buss & Kim 2005, Wampler 1986, Chan & Lawrence 1988, Sugihara 2011)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

import ikteach as ik
from ikteach.ik import rules as S


def cases(seed: int = 0):
    """(name, J, e): wide full-rank, two effectors, and rank-deficient Jacobians."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(4):
        out.append((f"full{k}", rng.normal(size=(3, 7 + k)), rng.normal(size=3)))
    out.append(("two_effectors", rng.normal(size=(6, 10)), rng.normal(size=6)))
    A = rng.normal(size=(3, 1)) @ rng.normal(size=(1, 9))  # rank 1
    out.append(("rank1", A, rng.normal(size=3)))
    B = rng.normal(size=(3, 2)) @ rng.normal(size=(2, 8))  # rank 2
    out.append(("rank2", B, rng.normal(size=3)))
    Z = rng.normal(size=(3, 6))
    Z[2] = 0.0  # a planar arm: the z row is zero
    out.append(("zero_row", Z, rng.normal(size=3)))
    return out


CASES = cases()
IDS = [c[0] for c in CASES]


@pytest.mark.parametrize(("name", "J", "e"), CASES, ids=IDS)
def test_pinv_is_numpy_pinv(name, J, e) -> None:
    s = np.linalg.svd(J, compute_uv=False)
    rcond = 1e-6 / s[0]  # the same absolute cut-off (σ > 1e-6) as numpy's relative one
    want = np.linalg.pinv(J, rcond=rcond) @ e
    np.testing.assert_allclose(S.pinv(J, e), want, atol=1e-10)
    np.testing.assert_allclose(S.pinv_matrix(J) @ e, want, atol=1e-10)
    np.testing.assert_allclose(ik.SOLVERS["numpy_pinv"](J, e), np.linalg.pinv(J) @ e, atol=1e-12)
    # Moore–Penrose: J J⁺ J = J, and J⁺e is the minimum-norm least-squares solution
    Jp = S.pinv_matrix(J)
    np.testing.assert_allclose(J @ Jp @ J, J, atol=1e-10)


@pytest.mark.parametrize(("name", "J", "e"), CASES, ids=IDS)
def test_lstsq_is_gelsd(name, J, e) -> None:
    want = scipy.linalg.lstsq(J, e, lapack_driver="gelsd")[0]
    np.testing.assert_allclose(S.lstsq(J, e), want, atol=1e-12)
    np.testing.assert_allclose(S.lstsq(J, e), np.linalg.lstsq(J, e, rcond=None)[0], atol=1e-9)


@pytest.mark.parametrize(("name", "J", "e"), CASES, ids=IDS)
@pytest.mark.parametrize("lam", [1e-3, 0.1, 1.0])
def test_dls_normal_equation_and_svd_forms(name, J, e, lam) -> None:
    m, n = J.shape
    normal_form = J.T @ np.linalg.inv(J @ J.T + lam ** 2 * np.eye(m)) @ e
    tall_form = np.linalg.inv(J.T @ J + lam ** 2 * np.eye(n)) @ J.T @ e  # the same vector
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    svd_form = sum(s[i] / (s[i] ** 2 + lam ** 2) * Vt[i] * (U[:, i] @ e) for i in range(len(s)))
    scale = max(1.0, np.abs(svd_form).max())
    tol = 1e-13 * np.linalg.cond(J @ J.T + lam ** 2 * np.eye(m)) * scale  # rounding ~ cond · ε
    tall_tol = 1e-13 * np.linalg.cond(J.T @ J + lam ** 2 * np.eye(n)) * scale
    np.testing.assert_allclose(normal_form, svd_form, atol=tol)
    np.testing.assert_allclose(tall_form, svd_form, atol=tall_tol)
    np.testing.assert_allclose(S.dls(J, e, lam=lam), normal_form, atol=tol)
    np.testing.assert_allclose(S.dls_svd(J, e, lam=lam), svd_form, atol=1e-12)
    np.testing.assert_allclose(S.dls(J, e, lam=lam), S.dls_svd(J, e, lam=lam), atol=tol)


@pytest.mark.parametrize(("name", "J", "e"), CASES, ids=IDS)
def test_transpose_alpha(name, J, e) -> None:
    JJe = J @ J.T @ e
    alpha = (e @ JJe) / (JJe @ JJe)
    np.testing.assert_allclose(S.transpose(J, e), alpha * J.T @ e, atol=1e-12)
    # α minimises |e − α J Jᵀ e|
    f = lambda a: np.linalg.norm(e - a * JJe)  # noqa: E731
    assert f(alpha) <= min(f(alpha * 0.99), f(alpha * 1.01))
    assert not np.any(S.transpose(np.zeros((len(e), 4)), e))


def sdls_longhand(J: np.ndarray, e: np.ndarray, gamma_max: float = np.pi / 4) -> np.ndarray:
    """Buss & Kim 2005, Fig. 4, written out (one effector per 3 rows)."""
    m, n = J.shape
    k = m // 3
    U, s, Vt = np.linalg.svd(J, full_matrices=False)

    def clamp(w, d):
        mx = np.max(np.abs(w))
        return w if mx <= d else w * d / mx

    rho = np.array([sum(np.linalg.norm(J[3 * l:3 * l + 3, j]) for l in range(k)) for j in range(n)])
    phi = np.zeros(n)
    for i in range(len(s)):
        if s[i] <= 1e-12 * max(s[0], 1.0):
            continue
        u, v = U[:, i], Vt[i]
        alpha = u @ e
        N = sum(np.linalg.norm(u[3 * l:3 * l + 3]) for l in range(k))
        M = sum(abs(v[j]) * rho[j] for j in range(n)) / s[i]
        gamma = min(1.0, N / M) * gamma_max
        phi = phi + clamp(alpha / s[i] * v, gamma)
    return clamp(phi, gamma_max)


@pytest.mark.parametrize(("name", "J", "e"), CASES, ids=IDS)
@pytest.mark.parametrize("gamma_max", [np.pi / 4, 0.1])
def test_sdls_per_buss_and_kim(name, J, e, gamma_max) -> None:
    got = S.sdls(J, e, gamma_max=gamma_max)
    np.testing.assert_allclose(got, sdls_longhand(J, e, gamma_max), atol=1e-12)
    assert np.max(np.abs(got)) <= gamma_max + 1e-12


def test_sdls_small_error_equals_pinv() -> None:
    """With the clamps inactive (small e) SDLS is the pseudoinverse step."""
    rng = np.random.default_rng(3)
    J = rng.normal(size=(3, 8))
    e = 1e-6 * rng.normal(size=3)
    np.testing.assert_allclose(S.sdls(J, e), np.linalg.pinv(J) @ e, atol=1e-15)


@pytest.mark.parametrize(("name", "J", "e"), CASES, ids=IDS)
def test_lm_forms(name, J, e) -> None:
    m, n = J.shape
    E = 0.5 * e @ e
    for wbar in (1e-3, 0.5):
        W_N = (E + wbar) * np.eye(n)
        sugihara = np.linalg.solve(J.T @ J + W_N, J.T @ e)  # (JᵀJ + W_N)⁻¹ Jᵀ e, as in the paper
        np.testing.assert_allclose(S.lm_sugihara(J, e, wbar=wbar), sugihara, atol=1e-9)
    assert ik.SOLVERS["lm"] is S.lm_sugihara
    for lam in (0.1, 1.0):
        chan = J.T @ np.linalg.inv(J @ J.T + lam * E * np.eye(m)) @ e
        if name.startswith("full") or name == "two_effectors":
            np.testing.assert_allclose(S.lm_chan(J, e, mu=lam), chan, atol=1e-9)
        else:  # rank-deficient: the damped matrix is still invertible because E > 0
            np.testing.assert_allclose(S.lm_chan(J, e, mu=lam), chan, atol=1e-7)


@pytest.mark.parametrize(("name", "J", "e"), CASES, ids=IDS)
def test_nullspace_projection_leaves_J_dtheta_unchanged(name, J, e) -> None:
    rng = np.random.default_rng(5)
    phi = rng.normal(size=J.shape[1])
    base = S.pinv(J, e)
    got = S.pinv_nullspace(J, e, phi=phi)
    np.testing.assert_allclose(J @ got, J @ base, atol=1e-9)
    Jp = S.pinv_matrix(J)
    np.testing.assert_allclose(got, base + (np.eye(J.shape[1]) - Jp @ J) @ phi, atol=1e-9)
    np.testing.assert_allclose(S.pinv_nullspace(J, e), base, atol=1e-12)


def test_normal_equations_full_rank_and_singular() -> None:
    rng = np.random.default_rng(6)
    J = rng.normal(size=(3, 7))
    e = rng.normal(size=3)
    np.testing.assert_allclose(S.normal(J, e), J.T @ np.linalg.inv(J @ J.T) @ e, atol=1e-10)
    np.testing.assert_allclose(S.normal(J, e), np.linalg.pinv(J) @ e, atol=1e-10)
    for _, Jd, ed in CASES[-3:]:
        with pytest.raises(ik.SingularJacobianError, match=r"J Jᵀ is singular .*rank of J is \d"):
            S.normal(Jd, ed)
    assert issubclass(ik.SingularJacobianError, np.linalg.LinAlgError)


def test_normal_on_a_planar_arm_makes_solve_report_singular() -> None:
    arm = ik.planar_arm((1.0, 1.0, 1.0))
    res = ik.solve(arm, [0.3, 0.3, 0.3], (1.5, 1.0, 0.0), end="link3", method="normal")
    assert res.reason == "singular" and not res.success
    assert "singular" in res.message and "rank" in res.message
    assert np.all(np.isfinite(res.pose.theta))
    assert res.iterations == 0


def test_solve_damped_matches_numpy() -> None:
    rng = np.random.default_rng(7)
    for m in (3, 6):
        J = rng.normal(size=(m, 9))
        e = rng.normal(size=m)
        for d in (0.0, 1e-3, 2.0):
            np.testing.assert_allclose(S.solve_damped(J, e, d), np.linalg.solve(J @ J.T + d * np.eye(m), e),
                                       rtol=1e-10, atol=1e-12)
    with pytest.raises(np.linalg.LinAlgError):
        S.solve_damped(np.zeros((3, 4)), np.ones(3), 0.0)


def test_registry_and_methods() -> None:
    assert {"transpose", "pinv", "lstsq", "numpy_pinv", "normal", "dls", "sdls", "lm", "lm_chan",
            "pinv_nullspace"} <= set(ik.SOLVERS)
    assert "ccd" in ik.METHODS and set(ik.SOLVERS) <= set(ik.METHODS)
    J = np.random.default_rng(8).normal(size=(3, 5))
    e = np.ones(3)
    for name, rule in ik.SOLVERS.items():
        assert rule.__doc__, name  # every rule carries its equation
        assert rule(J, e, unused_param=1).shape == (5,), name  # and ignores parameters it does not use


def test_damped_step3_fast_path_equals_the_formula() -> None:
    """The driver's float fast path ``damped_step3`` is ``Jᵀ (J Jᵀ + d I)⁻¹ e``, written out in NumPy."""
    rng = np.random.default_rng(3)
    for n in (3, 7, 12, 40):
        for d in (0.0, 1e-6, 0.01, 1.0):
            J = rng.normal(size=(3, n))
            e = rng.normal(size=3)
            want = J.T @ np.linalg.solve(J @ J.T + d * np.eye(3), e)
            got = S.damped_step3(J.tolist(), e.tolist(), d)
            assert got is not None
            np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-12 * np.abs(want).max())
    # rank-deficient J with no damping: not positive definite, the caller falls back to NumPy
    J = np.zeros((3, 5))
    J[0, 0] = 1.0
    assert S.damped_step3(J.tolist(), [1.0, 0.0, 0.0], 0.0) is None
