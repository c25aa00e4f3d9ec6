"""Keyframe search spec (lab/keyframe_search.py) that found RollOntoBelly:
from LyingBack, three asymmetric keyframes then LyingBelly, scored on how far the chest faces
the floor at the end (1 on the belly, -1 on the back), less a little for the head's contact.

    .venv/bin/python -m zenoqi.lab.keyframe_search lab/searches/roll_onto_belly.py --seed 6
"""
import mujoco
import numpy as np

START = "LyingBack"
TEMPLATE = [
    {"t": 0.8, "joints": {}},
    {"t": 0.8, "joints": {}},
    {"t": 0.8, "joints": {}},
    {"t": 1.5, "posture": "LyingBelly"},
]
JOINTS = {"LShoulderPitch": (-2.0, 2.08), "LShoulderRoll": (-0.31, 1.32), "LElbowRoll": (-1.54, -0.04),
          "RShoulderPitch": (-2.0, 2.08), "RShoulderRoll": (-1.32, 0.31), "RElbowRoll": (0.04, 1.54),
          "LHipRoll": (-0.37, 0.79), "LHipPitch": (-1.53, 0.48), "LKneePitch": (0.0, 2.11),
          "RHipRoll": (-0.79, 0.37), "RHipPitch": (-1.53, 0.48), "RKneePitch": (0.0, 2.11), "HeadYaw": (-2.0, 2.0)}
PARAMS = [(k, "t", 0.2, 1.5) for k in (0, 1, 2)] + [(k, j, *b) for k in (0, 1, 2) for j, b in JOINTS.items()]
# the guess the search starts from: left arm overhead, left knee up, head turned; then across
_G1 = {"LShoulderPitch": -1.0, "LShoulderRoll": -0.3, "LElbowRoll": -0.3, "RShoulderPitch": -1.5, "RShoulderRoll": 0.0,
       "RElbowRoll": 0.3, "LHipRoll": 0.0, "LHipPitch": -1.2, "LKneePitch": 2.0, "RHipRoll": 0.0, "RHipPitch": 0.0,
       "RKneePitch": 0.0, "HeadYaw": -1.0}
_G2 = dict(_G1, LHipRoll=-0.3, LHipPitch=-0.8, LKneePitch=1.0, LShoulderPitch=0.5)
_G3 = dict(_G2, LHipPitch=0.0, LKneePitch=0.0, HeadYaw=0.0)
MU = [0.8, 0.8, 0.8] + [_G1[j] for j in JOINTS] + [_G2[j] for j in JOINTS] + [_G3[j] for j in JOINTS]
AFTER = 1.0
POP, ELITE, ITERS = 40, 8, 10


def score(sim) -> float:
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, sim.d.xquat[sim.torso])
    chest_down = -R.reshape(3, 3)[2, 0]  # the torso's x axis (the chest) pointing at the floor
    contacts = sim.floor_contacts()
    return 3 * chest_down - (contacts.get("HeadPitch", 0.0) + contacts.get("HeadYaw", 0.0)) / 50
