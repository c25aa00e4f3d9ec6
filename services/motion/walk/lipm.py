r"""ZMP preview control of the linear inverted pendulum (Kajita et al., 2003), pure numpy.

Per horizontal axis the CoM state :math:`x = (c, \dot c, \ddot c)` is driven by its jerk
:math:`u` with period :math:`\Delta t`, and the zero-moment point is its output:

.. math::
    x_{k+1} = A x_k + B u_k, \quad p_k = C x_k, \quad
    A = \begin{pmatrix}1 & \Delta t & \Delta t^2/2\\ 0 & 1 & \Delta t\\ 0 & 0 & 1\end{pmatrix},
    B = \begin{pmatrix}\Delta t^3/6\\ \Delta t^2/2\\ \Delta t\end{pmatrix},
    C = (1,\ 0,\ -z_c/g).

The controller minimises :math:`\sum Q_e e_k^2 + R u_k^2` (``e`` the ZMP tracking error) on
the system augmented with the integral of the error, knowing the reference ``N`` samples
ahead:

.. math::
    u_k = -G_i \sum_{j \le k} e_j - G_x x_k - \sum_{j=1}^{N} G_d(j)\, p^{ref}_{k+j}.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

G = 9.81


def _dare(A: np.ndarray, B: np.ndarray, Q: np.ndarray, R: float, iters: int = 10000) -> np.ndarray:
    """The discrete algebraic Riccati equation's fixed point, by iteration."""
    P = Q.copy()
    for _ in range(iters):
        S = R + (B.T @ P @ B).item()
        Pn = A.T @ P @ A - (A.T @ P @ B) @ (B.T @ P @ A) / S + Q
        if np.max(np.abs(Pn - P)) < 1e-11 * max(1.0, np.max(np.abs(P))):
            return Pn
        P = Pn
    raise ArithmeticError("preview control: the Riccati iteration did not converge")


@dataclass(frozen=True)
class PreviewGains:
    Gi: float
    Gx: np.ndarray       # (3,)
    Gd: np.ndarray       # (N,)
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray


def preview_gains(dt: float, zc: float, horizon: int, Qe: float = 1.0, R: float = 1e-6) -> PreviewGains:
    """Gains for a CoM height ``zc`` [m], period ``dt`` [s] and ``horizon`` samples of preview."""
    if dt <= 0 or zc <= 0 or horizon < 1:
        raise ValueError(f"preview control needs dt > 0, zc > 0 and horizon >= 1 (got {dt}, {zc}, {horizon})")
    A = np.array([[1.0, dt, dt * dt / 2], [0.0, 1.0, dt], [0.0, 0.0, 1.0]])
    B = np.array([[dt ** 3 / 6], [dt * dt / 2], [dt]])
    C = np.array([[1.0, 0.0, -zc / G]])
    At = np.block([[np.eye(1), C @ A], [np.zeros((3, 1)), A]])
    Bt = np.vstack([C @ B, B])
    Qt = np.zeros((4, 4))
    Qt[0, 0] = Qe
    P = _dare(At, Bt, Qt, R)
    S = R + (Bt.T @ P @ Bt).item()
    K = (Bt.T @ P @ At) / S
    Ac = At - Bt @ K
    X = -Ac.T @ P @ np.array([[1.0], [0.0], [0.0], [0.0]])
    Gd = np.empty(horizon)
    Gd[0] = -K[0, 0]
    for j in range(1, horizon):
        Gd[j] = (Bt.T @ X).item() / S
        X = Ac.T @ X
    return PreviewGains(float(K[0, 0]), K[0, 1:].copy(), Gd, A, B, C)


#: the CoM heights :func:`shared_gains` rounds to [m]: a walk's gains at a height 0.5 mm off
#: differ by under 0.2 % (the standing height varies by less between two walks' starts)
ZC_STEP = 0.001


@lru_cache(maxsize=16)
def _gains_at(dt: float, zc_steps: int, horizon: int) -> PreviewGains:
    g = preview_gains(dt, zc_steps * ZC_STEP, horizon)
    for a in (g.Gx, g.Gd, g.A, g.B, g.C):
        a.setflags(write=False)  # shared by every walk that starts at this height
    return g


def shared_gains(dt: float, zc: float, horizon: int) -> PreviewGains:
    """:func:`preview_gains` at ``zc`` rounded to :data:`ZC_STEP`, computed once per height
    (the Riccati iteration takes some 2-5 ms: a walk starts under ALMotion's lock)."""
    if zc <= 0:
        raise ValueError(f"preview control needs zc > 0 (got {zc})")
    return _gains_at(dt, max(1, round(zc / ZC_STEP)), horizon)


class PreviewController:
    """Both horizontal axes at once: ``state`` is (3, 2), columns x and y."""

    def __init__(self, gains: PreviewGains, com_xy: np.ndarray) -> None:
        self.g = gains
        self.state = np.zeros((3, 2))
        self.state[0] = com_xy
        self.err_sum = np.zeros(2)

    @property
    def horizon(self) -> int:
        return len(self.g.Gd)

    def zmp(self) -> np.ndarray:
        return (self.g.C @ self.state)[0]

    def step(self, zmp_ref: np.ndarray) -> np.ndarray:
        """One period with the reference ``zmp_ref`` (horizon, 2) from now on; returns the CoM (x, y)."""
        if zmp_ref.shape != (self.horizon, 2):
            raise ValueError(f"zmp_ref must be ({self.horizon}, 2), got {zmp_ref.shape}")
        g = self.g
        self.err_sum += self.zmp() - zmp_ref[0]
        # in coordinates centred on the CoM: the law is translation invariant only if
        # Gx[0] = -sum(Gd), which a finite preview misses by a little; far from the origin (a
        # walk's odometry goes on across walks) that little times the distance was a jerk that
        # threw the robot (15 m out, the walk fell within 1.1 s)
        c0 = self.state[0].copy()
        rel = self.state.copy()
        rel[0] -= c0
        u = -g.Gi * self.err_sum - g.Gx @ rel - g.Gd @ (zmp_ref - c0)
        self.state = g.A @ self.state + g.B @ u[None, :]
        return self.state[0].copy()
