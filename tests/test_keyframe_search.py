"""The keyframe search: the cross-entropy loop on a known function, and a spec played on the
simulator."""
import numpy as np
import pytest

from zenoqi.lab.keyframe_search import Spec, cross_entropy


def test_cross_entropy_finds_the_maximum_inside_the_box():
    target = np.array([0.3, -0.7, 1.2])
    x, f = cross_entropy(lambda x: -float(np.sum((x - target) ** 2)), np.zeros(3), np.ones(3),
                         -np.full(3, 2.0), np.full(3, 2.0), population=30, elite=6, iterations=25,
                         rng=np.random.default_rng(1))
    assert np.allclose(x, target, atol=0.05) and f > -0.01


def test_cross_entropy_stays_in_its_bounds():
    x, _ = cross_entropy(lambda x: float(x[0]), np.zeros(1), np.ones(1), np.array([-1.0]), np.array([0.5]),
                         iterations=5)
    assert x[0] == pytest.approx(0.5)  # the best is on the bound, not past it


def test_cross_entropy_refuses_bad_arguments():
    with pytest.raises(ValueError, match="one shape"):
        cross_entropy(lambda x: 0.0, np.zeros(2), np.ones(3), np.zeros(2), np.ones(2))
    with pytest.raises(ValueError, match="elite <= population"):
        cross_entropy(lambda x: 0.0, np.zeros(1), np.ones(1), np.zeros(1), np.ones(1), population=4, elite=5)


SPEC = '''
START = "Crouch"
TEMPLATE = [{"t": 0.5, "joints": {}}, {"t": 0.5, "joints": {}}]
PARAMS = [(0, "HeadYaw", -0.5, 0.5), (1, "t", 0.2, 1.0)]
JITTER, JIT_FROM = 0.1, 0
AFTER = 0.5
def score(sim):
    return -abs(sim.joint_angles()["HeadYaw"] - 0.3)
'''


def test_a_spec_turns_parameters_into_keyframes_and_a_score_on_the_simulator(tmp_path):
    path = tmp_path / "spec.py"
    path.write_text(SPEC)
    spec = Spec(str(path))
    kfs = spec.keyframes(np.array([0.3, 0.4]))
    assert kfs == [{"t": 0.5, "joints": {"HeadYaw": 0.3}}, {"t": 0.4, "joints": {}}]
    assert spec.keyframes(np.array([0.3, 0.4]), jitter_seed=3) == spec.keyframes(np.array([0.3, 0.4]), jitter_seed=3)
    assert spec.keyframes(np.array([0.3, 0.4]), jitter_seed=3)[0]["joints"]["HeadYaw"] != 0.3
    # the head went where each candidate asked: score = -|HeadYaw - 0.3|
    assert spec(np.array([0.3, 0.4])) > -0.05 and spec(np.array([-0.4, 0.4])) < -0.6


def test_a_bad_spec_names_what_is_missing(tmp_path):
    path = tmp_path / "spec.py"
    path.write_text("START = 'Crouch'\nTEMPLATE = []\n")
    with pytest.raises(ValueError, match="needs PARAMS, score"):
        Spec(str(path))
    path.write_text(SPEC.replace('(1, "t", 0.2, 1.0)', '(5, "t", 0.2, 1.0)'))
    with pytest.raises(ValueError, match=r"PARAMS\[1\].*out of range"):
        Spec(str(path))
