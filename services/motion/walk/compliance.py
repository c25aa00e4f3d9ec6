r"""Static joint torques of the standing robot, to offset compliant position servos.

A position servo of stiffness :math:`k` holds a joint :math:`\tau / k` short of its target
under a load :math:`\tau`; on the simulated NAO (about 30 N*m/rad) that is several hundredths
of a radian at the knees, enough to spoil a walk. In static equilibrium with contact wrenches
:math:`\lambda_f` on the feet,

.. math::
    g(q) = S^\top \tau + \sum_f J_f^\top \lambda_f,

whose six floating-base rows fix the wrenches (one foot: exactly; two: the least-weighted
split, the weights from the share of the weight each foot carries) and whose joint rows then
give :math:`\tau`. Commanding :math:`q + \tau / k` lands the joint at :math:`q`.
"""
from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pinocchio as pin


def static_torques(model: pin.Model, data: pin.Data, q: np.ndarray, frames: Mapping[int, float]) -> np.ndarray:
    """Joint torques (``nv - 6``) holding ``q`` with the feet ``frames`` {frame id: load share}.

    ``q``'s free-flyer orientation must be the torso's in the world (gravity along -z).
    """
    g = pin.computeGeneralizedGravity(model, data, q)
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    Js, ws = [], []
    for fid, share in frames.items():
        Js.append(pin.getFrameJacobian(model, data, fid, pin.ReferenceFrame.LOCAL))
        ws.append(np.full(6, 1.0 / max(share, 1e-3)))
    J = np.vstack(Js)                       # (6k, nv)
    A = J[:, :6].T                          # base rows: A @ lam = g_base
    Winv = np.diag(1.0 / np.concatenate(ws))
    lam = Winv @ A.T @ np.linalg.solve(A @ Winv @ A.T, g[:6])
    return g[6:] - J[:, 6:].T @ lam
