"""A fast subset of `zenoqi bench falls` as a regression guard: it asserts the behaviour
(silent on a benign run, a fall caught before impact in its sector, legs limp), not timings."""
import pytest

from zenoqi.services.bench import falls as ev


@pytest.fixture(scope="module")
def rig():
    r = ev.Rig()
    yield r
    r.close()


def test_benign_run_is_silent_and_a_push_is_caught_in_its_sector(rig, tmp_path):
    suite = {r.name: r for r in ev.runs()}
    calm, push = suite["light push, survived"], suite["push +0 deg 6 N*s"]
    calm.result = ev.play(rig, calm)
    assert not calm.result["fell"] and not {"virtual", ev.ACTING} & set(calm.result["first"])
    push.result = ev.play(rig, push, fall_manager=False)  # the natural fall, detectors in shadow mode
    r = push.result
    assert r["fell"] and r["impact"] is not None and r["cut"] is None  # no reflex: nothing cut
    t, direction = r["first"]["virtual"]
    assert t < r["impact"] and ev.sector_of(direction) == "Forward"
    on = ev.play(rig, push, fall_manager=True)
    act = on["first"][ev.ACTING][0]  # the acting detector's decision: the cut follows it
    assert on["cut"] is not None and 0 <= on["cut"] - act <= 40  # within two cycles
    push.result.update(cut=on["cut"] - act, head_speed_off=r["head_speed"],
                       head_speed=on["head_speed"], protected=on)
    # the CoM projection leaves the first polygon, then the virtual one, before the impact
    m = ev.margins(r["trace"], r["t0"])
    out_first = next(t for t, d in zip(*m["first polygon (feet in contact)"]) if d < 0)
    out_virtual = next(t for t, d in zip(*m["virtual polygon"]) if d < 0)
    assert out_first <= out_virtual < (r["impact"] - r["t0"]) / 1000.0
    ev.report([calm, push], tmp_path)
    for png in ("bench_falls_lead.png", "bench_falls_polygons.png", "bench_falls_filmstrip.png"):
        assert (tmp_path / png).stat().st_size > 1000, png


def test_a_push_in_the_walks_single_support_meets_one_foot_in_the_air(rig):
    run = next(r for r in ev.runs() if r.name == "single support, push +0 deg 1.5 N*s")
    run.result = ev.play(rig, run, fall_manager=False)
    assert min(rig.push_loads.values()) < ev.LIFTED_KG < max(rig.push_loads.values())


def test_the_confusion_table_scores_against_what_happened(capsys):
    def run(name, kind, first, impact, push_deg=None):
        r = ev.Run(name, kind, lambda _r: None, push_deg=push_deg)
        r.result = {"first": first, "impact": impact}
        return r
    suite = [run("walk", "benign", {"prior_art": (100.0, 0.0)}, None),
             run("fall", "fall", {"virtual": (100.0, 10.0), "tilt": (400.0, 10.0)}, 300.0, 0.0),
             run("probe fell", "probe", {"virtual": (50.0, -125.0)}, 250.0, -112.5),   # Left, 7.5 deg off Back
             run("probe up", "probe", {"prior_art": (80.0, 0.0)}, None, 0.0)]
    ev.confusion(suite)
    out = capsys.readouterr().out
    assert "2 (2 from StandInit" in out and "0 in the other states" in out and "1 fell, 1 survived" in out
    rows = {
        line.split()[0]: line.split()
        for line in out.splitlines()
        if line.split()[:1] and line.split()[0] in ev.DETECTORS
    }
    assert rows["virtual"][1:5] == ["2", "0", "0", "2"]      # both falls caught, no alarm
    assert rows["virtual"][-1] == "2/2"                      # the boundary push counts Back or Left
    assert rows["prior_art"][1:5] == ["0", "2", "2", "0"]    # alarms on the walk and the survived push
    assert rows["tilt"][1:3] == ["0", "2"]                   # after the impact is not caught
    assert "survived, yet alarmed: probe up: prior_art" in out
    assert ev.sectors_allowed(-112.5) == {"Back", "Left"} and ev.sectors_allowed(0.0) == {"Forward"}


def test_the_suite_covers_what_the_issue_lists():
    names = [r.name for r in ev.runs()]
    kinds = {r.kind for r in ev.runs()}
    assert kinds == {"benign", "fall", "probe"}
    probes = [r for r in ev.runs() if r.kind == "probe"]
    assert len({r.push_deg for r in probes}) >= 16 and len(probes) >= 56  # more directions than eight
    assert sum(n.startswith("single support") for n in names) == 8
    assert sum(n.startswith("push ") and "walking" not in n for n in names) == 16  # 8 directions x 2
    assert any("walking" in n for n in names) and any("encoder" in n for n in names)
    assert {"walk forward 20 steps", "walk sideways 20 steps", "turn in place 180 deg", "held in the air",
            "sit down, hand brake (Fig. 1e)", "lie down on the back", "lie down on the belly"} <= set(names)


def test_the_suite_covers_the_states_a_robot_can_fall_from():
    suite = ev.runs()
    cats = {}
    for r in suite:
        cats.setdefault(r.category, []).append(r)
    assert len(suite) >= 150
    assert {"arm poses", "Cartesian moves", "transitions", "walking at full speed", "crouched", "double pushes",
            "floor moves and lifts", "kneeling"} <= set(cats)
    names = {r.name for r in suite}
    assert all(r.alone in names for r in cats["double pushes"])  # each first push alone is a run too
    assert len(ev.ARM_POSES) >= 6 and len(cats["arm poses"]) >= 6 * 4
    assert {n for n in ev.FULL_SPEED} == {"forward", "backward", "left", "right"}
    # every state but the floor moves both disturbs the robot and leaves it alone, or pushes it
    # hard enough for the simulator to decide
    for c, runs in cats.items():
        if c != "floor moves and lifts":
            assert any(r.kind in ("fall", "probe") for r in runs), c


def test_the_per_state_table_scores_each_state_and_the_lead_as_a_share(capsys):
    def run(name, kind, cat, first, impact, push=None, push_deg=0.0):
        r = ev.Run(name, kind, lambda _r: None, push_deg=push_deg, category=cat)
        r.result = {"first": first, "impact": impact, "push": push}
        return r
    a = ev.ACTING
    suite = [run("arm fell", "probe", "arm poses", {a: (200.0, 0.0)}, 600.0, push=100.0),   # lead 400 of 500
             run("arm missed", "probe", "arm poses", {a: (700.0, 0.0)}, 600.0, push=100.0),  # after the impact
             run("arm survived", "probe", "arm poses", {a: (300.0, 0.0)}, None, push=100.0),  # a false alarm
             run("crouched", "probe", "crouched", {a: (150.0, 90.0)}, 500.0, push=100.0, push_deg=90.0)]
    assert ev.lead_share(suite[0]) == pytest.approx(0.8) and ev.lead_share(suite[1]) is None
    ev.by_category(suite)
    out = capsys.readouterr().out
    rows = {line[:24].strip(): line[24:].split() for line in out.splitlines() if line[:24].strip() in
            ("arm poses", "crouched", "overall")}
    assert rows["arm poses"][:6] == ["3", "2", "1", "1", "1", "1"]  # runs falls caught missed quiet alarms
    assert rows["arm poses"][6:9] == ["400", "ms", "0.80"]
    assert rows["crouched"][:6] == ["1", "1", "1", "0", "0", "0"] and rows["crouched"][-1] == "1/1"
    assert rows["overall"][:6] == ["4", "3", "2", "1", "1", "1"]
    assert "false alarm: arm survived (arm poses)" in out and "missed: arm missed (arm poses)" in out


def test_a_decision_a_second_push_proved_wrong_and_a_kneeling_fall_judged_where_it_went(capsys):
    a = ev.ACTING

    def run(name, cat, first, impact, pushes=(100.0,), alone=None, push_deg=0.0, fall_deg=None, by="push"):
        r = ev.Run(name, "probe", lambda _r: None, push_deg=push_deg, category=cat, alone=alone, sector_by=by)
        r.result = {"first": first, "impact": impact, "push": pushes[0], "pushes": list(pushes), "fall_deg": fall_deg}
        return r
    suite = [run("alone fell", "standing", {a: (200.0, 0.0)}, 700.0),
             run("alone stood", "standing", {}, None),
             # decided before the second push, whose first push alone fells the robot: right at the time
             run("saved", "double pushes", {a: (200.0, 0.0)}, None, (100.0, 500.0), "alone fell"),
             # decided after the second push: a false alarm
             run("late", "double pushes", {a: (600.0, 0.0)}, None, (100.0, 500.0), "alone fell"),
             # the first push alone does not fell it: a false alarm
             run("wrong", "double pushes", {a: (200.0, 0.0)}, None, (100.0, 500.0), "alone stood"),
             # pushed back, fell forward: the sector is judged on where it fell
             run("kneeling", "kneeling", {a: (300.0, 2.0)}, 600.0, push_deg=180.0, fall_deg=1.0, by="fall")]
    assert [ev.rescued(r, a, suite) for r in suite[2:5]] == [True, False, False]
    ev.by_category(suite)
    out = capsys.readouterr().out
    rows = {line[:24].strip(): line[24:].split() for line in out.splitlines()}
    assert rows["double pushes"][:6] == ["3", "0", "0", "0", "3", "2"]  # runs falls caught missed quiet alarms
    assert rows["kneeling"][-1] == "1/1"
    assert "  false alarm: late" in out and "  false alarm: wrong" in out and "  false alarm: saved" not in out
    assert "alone fells the robot (alone fell: on the floor)" in out
