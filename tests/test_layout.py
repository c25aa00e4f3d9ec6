"""The layout holds: the robot description imports nothing of the simulator, the services or
the network stack, the simulator no service, the controllers and the LoLA backend no simulator,
ALMotion's parts reach the world only through the motion bus's interface, and no module
imports itself back through others (no import circles)."""
import ast
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("services", "robot_sim", "shared_memory", "lab")


def _z(name: str) -> str:
    """A module's import name: the concern folders are zenoqi's subpackages."""
    return f"zenoqi.{name}" if name.split(".")[0] in PACKAGES else name


def _module(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return _z(".".join(parts[:-1] if parts[-1] == "__init__" else parts))


def _imports(path: Path, top_level_only: bool) -> set[str]:
    """Modules ``path`` imports (relative imports resolved); ``top_level_only``: what runs at import."""
    tree = ast.parse(path.read_text())
    mod = _module(path)
    package = mod if path.name == "__init__.py" else mod.rpartition(".")[0]
    nodes = tree.body if top_level_only else list(ast.walk(tree))
    out = set()
    for n in nodes:
        if isinstance(n, ast.Import):
            out |= {a.name for a in n.names}
        elif isinstance(n, ast.ImportFrom):
            base = n.module or ""
            if n.level:
                anchor = package.split(".")[: len(package.split(".")) - n.level + 1]
                base = ".".join(anchor + ([n.module] if n.module else []))
            out.add(base)
            out |= {f"{base}.{a.name}" for a in n.names}  # `from pkg import module`
    return out


def _files(*roots: str) -> list[Path]:
    return [p for r in roots for p in sorted((ROOT / r).rglob("*.py"))]


def _known() -> set[str]:
    return {_module(p) for p in _files(*PACKAGES)}


def _violations(files: list[Path], forbidden: tuple[str, ...], allowed: tuple[str, ...] = (), top: bool = False):
    forbidden, allowed = tuple(map(_z, forbidden)), tuple(map(_z, allowed))
    return [(_module(p), m) for p in files for m in _imports(p, top)
            if m.startswith(forbidden) and not m.startswith(allowed)]


def test_the_description_imports_nothing_of_the_simulator_or_the_services():
    files = _files("robot_sim/description")
    assert files and not _violations(files, ("services", "robot_sim"), ("zenoqi.robot_sim.description",))


def test_the_description_loads_no_network_stack():
    """NAOqi's names (shared_memory.keys) come without the client and Zenoh."""
    code = ("import sys, zenoqi.robot_sim.description.postures, zenoqi.robot_sim.description.kinematic_model, "
            "zenoqi.services.motion.tasks; "
            "print(sorted(m for m in sys.modules "
            "if m.startswith(('zenoh', 'zenoqi.shared_memory.client', 'msgpack'))))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


#: what the shell keeps to itself: the arbiter, the lock, the raw send and the reflex's lock
BUS_PRIVATE = {"tasks", "cond", "send_raw", "reflex_lock", "blind", "falls"}


def _bus_reaches(path: Path) -> list[tuple[int, str]]:
    """Each ``bus.x`` / ``self.bus.x`` a module uses: (line, x)."""
    out = []
    for n in ast.walk(ast.parse(path.read_text())):
        if isinstance(n, ast.Attribute):
            v = n.value
            if (isinstance(v, ast.Name) and v.id == "bus") or (isinstance(v, ast.Attribute) and v.attr == "bus"):
                out.append((n.lineno, n.attr))
    return out


def test_motion_parts_reach_the_world_only_through_the_bus_interface():
    from zenoqi.services.motion.bus import MotionBus
    bus = MotionBus(lambda _c: None, lambda _d: None, lambda *_a: None, None, 1.0, 20.0)
    public = {a for a in dir(bus) if not a.startswith("_")} - BUS_PRIVATE
    parts = [p for p in _files("services/motion") if p.name not in ("service.py", "bus.py")]
    bad = [(str(p.relative_to(ROOT)), line, a) for p in parts for line, a in _bus_reaches(p) if a not in public]
    assert not bad, f"parts reaching past the bus's interface: {bad}"
    assert _bus_reaches(ROOT / "services/motion/joints.py"), "the check found no reach at all"


#: what looks like an ALMemory key or event of ours: a service's namespace, the DCM's devices,
#: NAOqi's ALRobotPose names
KEY_LIKE = re.compile(r"^(DCM|ALMemory|ALMotion|ALRobotPose|ALRobotPosture|ALNotificationManager|Device)/\w"
                      r"|^(robotPose\w*|robotHasFallen|PostureFamilyChanged)$")
#: names of ours that are also a method's (ALMotion.robotIsWakeUp), said as the method's
KEY_AND_METHOD = {"robotIsWakeUp"}


def _key_literals(path: Path) -> list[tuple[int, str]]:
    """String literals (and f-strings' fixed heads) in ``path`` that spell an ALMemory key."""
    import zenoqi.shared_memory.keys as keys
    names = {v for v in vars(keys).values() if isinstance(v, str) and "/" in v} - {keys.DEV}
    out = []
    for n in ast.walk(ast.parse(path.read_text())):
        if isinstance(n, ast.Constant) and isinstance(n.value, str):
            text = n.value
        elif isinstance(n, ast.JoinedStr):
            text = "".join(str(v.value) if isinstance(v, ast.Constant) else "{}" for v in n.values)
            if "/CycleStats/" in text:
                out.append((n.lineno, text))
                continue
        else:
            continue
        if text not in KEY_AND_METHOD and (text in names or KEY_LIKE.match(text)):
            out.append((n.lineno, text))
    return out


def test_every_key_name_is_spelled_in_shared_memory_keys_only():
    """A key written as a literal elsewhere drifts from the one its reader uses: every service,
    the view, the CLI and the benches take ALMemory key and event names from shared_memory.keys."""
    files = [p for p in _files(*PACKAGES) if p.relative_to(ROOT).as_posix() != "shared_memory/keys.py"]
    bad = [(str(p.relative_to(ROOT)), line, text) for p in files for line, text in _key_literals(p)]
    assert not bad, f"key names spelled outside shared_memory/keys.py: {bad}"
    probe = ROOT / "shared_memory/keys.py"
    assert len(_key_literals(probe)) > 20, "the check finds no key in keys.py itself"


def _topic_spellings(path: Path) -> list[tuple[int, str]]:
    """Zenoh topics spelled by hand: a literal under the default robot's namespace, or an
    f-string that starts with a namespace variable and a slash."""
    out = []
    for n in ast.walk(ast.parse(path.read_text())):
        if isinstance(n, ast.Constant) and isinstance(n.value, str) and re.match(r"^/?nao/\w", n.value):
            out.append((n.lineno, n.value))
        elif isinstance(n, ast.JoinedStr) and len(n.values) > 1 and isinstance(n.values[0], ast.FormattedValue):
            head, nxt = ast.unparse(n.values[0].value), n.values[1]
            if re.search(r"\b(ns|namespace)$", head) and isinstance(nxt, ast.Constant) and str(nxt.value)[:1] == "/":
                out.append((n.lineno, ast.unparse(n)))
    return out


def test_every_topic_is_spelled_in_zconf_only():
    """The services, the ACL, the gateway and the recorder take the topic layout from
    shared_memory.zconf.Keys, so a robot's namespace reaches every one of them."""
    files = [p for p in _files(*PACKAGES) if p.relative_to(ROOT).as_posix() != "shared_memory/zconf.py"]
    bad = [(str(p.relative_to(ROOT)), line, text) for p in files for line, text in _topic_spellings(p)]
    assert not bad, f"topics spelled outside shared_memory/zconf.py: {bad}"
    assert len(_topic_spellings(ROOT / "shared_memory/zconf.py")) > 10, "the check finds no topic in zconf itself"


def test_nothing_that_runs_imports_the_offline_tools():
    assert not _violations(_files("services", "robot_sim", "shared_memory"), ("lab",))


#: what ALMotion's parts may import of the motion package: the bus and what it speaks of (tasks,
#: snapshots, commands, config), joint control (the one motion part others play their moves
#: through), the pure helpers of their own folder; never the shell, never another part
M = "zenoqi.services.motion"
MOTION_SHARED = (f"{M}.bus", f"{M}.tasks", f"{M}.snapshot",
                 f"{M}.commands", f"{M}.config", f"{M}.joints")
#: the part-to-part imports kept, each for a pure piece the other part owns
MOTION_SHARED_BY = {
    (f"{M}.cartesian.control", f"{M}.fall_manager.support"): "the inertial vertical",
    (f"{M}.self_collision", f"{M}.cartesian.ik"): "the arms' kinematic model",
}
MOTION_PARTS = (f"{M}.walk", f"{M}.postures", f"{M}.cartesian",
                f"{M}.fall_manager", f"{M}.idle", f"{M}.smart_stiffness",
                f"{M}.safe_state", f"{M}.self_collision")


def test_motion_parts_import_no_other_part_and_not_the_shell():
    bad = []
    for p in _files("services/motion"):
        mod = _module(p)
        if mod in (f"{M}.service", M, f"{M}.__main__", f"{M}.config"):
            continue  # the shell and its entry point, and the config that gathers every part's
        own = next((part for part in MOTION_PARTS if mod == part or mod.startswith(part + ".")), None)
        for m in _imports(p, False):
            if not m.startswith(M) or m.startswith(MOTION_SHARED) or m == M:
                continue
            if any(mod == a and m.startswith(b) for a, b in MOTION_SHARED_BY):
                continue
            if m.startswith(f"{M}.service") or own is None or not (m == own or m.startswith(own + ".")):
                bad.append((mod, m))
    assert not bad, f"motion parts importing another part or the shell: {bad}"


def test_the_motion_shell_writes_no_part_s_attributes():
    """ALMotion's shell wires its parts and calls them; it does not set their state from
    outside (a part's attribute is the part's)."""
    parts = {"walk", "joints", "postures", "cartesian", "smart", "idle", "collision", "posture"}
    tree = ast.parse((ROOT / "services/motion/service.py").read_text())
    bad = [(n.lineno, ast.unparse(t)) for n in ast.walk(tree) if isinstance(n, (ast.Assign, ast.AugAssign))
           for t in (n.targets if isinstance(n, ast.Assign) else [n.target])
           if isinstance(t, ast.Attribute) and isinstance(t.value, ast.Attribute) and t.value.attr in parts
           and isinstance(t.value.value, ast.Name) and t.value.value.id == "self"]
    assert not bad, f"the shell sets its parts' attributes: {bad}"


def test_the_simulator_imports_no_service():
    assert not _violations(_files("robot_sim"), ("services",))


def test_controllers_and_the_lola_backend_load_no_simulator():
    files = _files("services/motion") + [ROOT / "services/dcm/backends/lola.py", ROOT / "robot_sim/description/lola.py"]
    # nothing of the simulator, not even inside a function: the tools that play moves on it
    # (the keyframe search, the transitions' filmstrips) live in lab/
    assert not _violations(files, ("robot_sim", "mujoco"), ("zenoqi.robot_sim.description",))
    code = ("import sys, zenoqi.services.motion.service, zenoqi.services.dcm.backends.lola; "
            "print(sorted(m for m in sys.modules "
            "if m.startswith(('zenoqi.robot_sim.sim', 'zenoqi.robot_sim.render', 'mujoco'))))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


def test_no_import_circles():
    # every import counts, those inside functions and TYPE_CHECKING blocks too: a circle there
    # is still two modules that cannot be read or moved apart
    known = _known()
    # a module's own parent packages are initialised before it: an import of them is no circle
    graph = {m: {n for n in _imports(p, False) if n in known and n != m and not m.startswith(n + ".")}
             for p in _files(*PACKAGES) for m in [_module(p)]}
    state: dict[str, int] = {}

    def visit(m: str, path: list[str]) -> None:
        state[m] = 1
        for n in graph.get(m, ()):
            if state.get(n) == 1:
                pytest.fail("import circle: " + " -> ".join(path[path.index(n):] + [n]) if n in path else n)
            if n not in state:
                visit(n, path + [n])
        state[m] = 2

    for m in graph:
        if m not in state:
            visit(m, [m])


def test_every_import_names_zenoqi_s_subpackages_not_bare_top_level_names():
    """The concern folders install as zenoqi's subpackages (a wheel squats no generic name such
    as ``services``): a bare ``import services`` would fail outside the checkout, and in it load a
    second copy of every module beside zenoqi's."""
    files = _files(*PACKAGES, "tests", "tools", "docker")
    bare = [(str(p.relative_to(ROOT)), m) for p in files if "rootfs" not in str(p)
            for m in _imports(p, False) if m.split(".")[0] in PACKAGES]
    assert not bare, f"bare top-level imports of zenoqi's subpackages: {bare}"
