"""Who moves which joint: ALMotion's motion tasks and their joint claims (pure).

As in NAOqi, every motion request becomes a *task* that books the resources it commands: a
joint's position, its stiffness, or both. As in ros2_control's command-interface claims, one
resource has one owner at a time:

- an *exclusive* task (the walk, a posture move) owns its joints' position and stiffness; a
  new task that needs any of them is **refused**, naming the owner (stop it first:
  ``stopMove`` or ``killTask``), because cutting a walk or a get-up short would drop the robot;
- any other task (an interpolation, ``setAngles``) is **replaced**: the new one ends it and
  takes the joints over (NAOqi's reactive joint control: the newest target wins);
- the fall manager's reflex, the safe state and ``killAll`` end every task at once;
- a *background* task (Smart Stiffness lowering a still joint, the walk's closing glide) owns
  what it writes like any other but yields to every task: it never refuses one, is replaced by
  any that needs its resources, and is neither listed (NAOqi's getTaskList does not show these)
  nor counted when asking whether a joint is free.

Every command a part sends goes out under a task that owns its key (``MotionBus.send``);
:func:`resource_of` says which resource a DCM command writes.

A blocking caller waits on its task: it ends ``done`` when its motion has played, or with the
reason it was ended (``Task.ended``), which the caller turns into its error.
"""
from __future__ import annotations

import itertools
from collections.abc import Iterable
from dataclasses import dataclass, field

from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import MotionRefused

POSITION, STIFFNESS = "Position", "Stiffness"
DONE = "done"
PREEMPTED = "preempted by the fall manager"
_KINDS = {"Position": POSITION, "Hardness": STIFFNESS}


def resource_of(cmd: list) -> tuple[str, str]:
    """The (joint, kind) a DCM command ``[actuator, update, points]`` writes; ``ValueError``
    for an actuator that is no joint's position or stiffness."""
    parts = str(cmd[0]).split("/") if cmd else []
    if len(parts) == 4 and parts[0] in K.MOTOR_JOINTS and parts[1] in _KINDS and parts[2:] == ["Actuator", "Value"]:
        return parts[0], _KINDS[parts[1]]
    raise ValueError(f"not a joint actuator command: {cmd[:1]!r}")


@dataclass
class Task:
    """One motion task: what it is, what it owns and, once over, why it ended."""

    id: int
    name: str
    resources: frozenset[tuple[str, str]]   # (joint, POSITION | STIFFNESS)
    exclusive: bool
    start_ms: float
    end_ms: float | None = None              # None: runs until ended (a walk)
    ended: str | None = None
    background: bool = False                 # yields to every task, not listed
    replaced_by: int | None = None           # the task that took its resources over, if one did
    #: the fall manager's fall count when the task began: a task begun before the latest fall
    #: is over, whether or not the cycle has ended it yet
    epoch: int = 0
    #: the posted call that started it (NAOqi's BrokerTaskID; 0: not posted)
    broker: int = 0

    @property
    def joints(self) -> list[str]:
        return sorted({j for j, _ in self.resources})

    @property
    def running(self) -> bool:
        return self.ended is None

    def row(self) -> list:
        """NAOqi's getTaskList entry: [name, motion id, broker task id (the posted call's; 0:
        not posted), priority (one level here: 0), resources ("Joint/Position" or
        "Joint/Stiffness"), removed on collision (False: NAOqi's own)]."""
        return [self.name, self.id, self.broker, 0, [f"{j}/{r}" for j, r in sorted(self.resources)], False]


def resources(joints: Iterable[str], *kinds: str) -> frozenset[tuple[str, str]]:
    return frozenset((j, k) for j in joints for k in (kinds or (POSITION,)))


@dataclass
class TaskArbiter:
    """The running tasks and their claims. Not thread-safe: the shell calls it under its lock."""

    tasks: dict[int, Task] = field(default_factory=dict)
    _ids: itertools.count = field(default_factory=lambda: itertools.count(1))

    def owner(self, resource: tuple[str, str]) -> Task | None:
        for t in self.tasks.values():
            if resource in t.resources:
                return t
        return None

    def foreground(self) -> list[Task]:
        """The tasks a user sees (getTaskList): every running one but the background ones."""
        return [t for t in sorted(self.tasks.values(), key=lambda t: t.id) if not t.background]

    def busy(self, joints: Iterable[str], kind: str | None = None) -> list[Task]:
        """The foreground tasks holding any of ``joints`` (only its ``kind`` of resource, when
        given): what makes a joint not free for areResourcesAvailable, idle and Smart Stiffness."""
        wanted = set(joints)
        return [t for t in self.foreground() if any(j in wanted and kind in (None, k) for j, k in t.resources)]

    def conflicts(self, wanted: frozenset[tuple[str, str]], exclusive: bool = False) -> list[Task]:
        """Running tasks that hold any of ``wanted`` (an exclusive task: any of its joints)."""
        joints = {j for j, _ in wanted}
        return [t for t in self.tasks.values()
                if (wanted & t.resources) or ((exclusive or t.exclusive) and joints & {j for j, _ in t.resources})]

    def check(self, name: str, wanted: frozenset[tuple[str, str]], exclusive: bool = False) -> None:
        """Raise :class:`MotionRefused` when an exclusive task holds what ``name`` needs."""
        for t in self.conflicts(wanted, exclusive):
            if t.exclusive and not t.background:
                shared = sorted({j for j, _ in wanted} & set(t.joints))
                raise MotionRefused(f"ALMotion.{name}: {', '.join(shared[:4])}{'...' if len(shared) > 4 else ''} "
                                    f"in use by task {t.id} ({t.name}); stopMove or killTask({t.id}) first")

    def start(self, name: str, wanted: frozenset[tuple[str, str]], now_ms: float, end_ms: float | None = None,
              exclusive: bool = False, background: bool = False, epoch: int = 0,
              broker: int = 0) -> tuple[Task, list[Task]]:
        """Book ``wanted`` for a new task: refused when an exclusive task holds any of it,
        else the tasks holding it are ended. Returns the task and the tasks it replaced.

        A background task takes only what no foreground task holds (asking for more is a
        part's mistake: ``ValueError``) and is never exclusive."""
        if background:
            if exclusive:
                raise ValueError(f"{name}: a background task cannot be exclusive")
            held = [t for t in self.conflicts(wanted) if not t.background]
            if held:
                raise ValueError(f"{name}: a background task cannot take joints task {held[0].id} "
                                 f"({held[0].name}) holds")
        self.preempt(epoch)
        self.check(name, wanted, exclusive)
        task = Task(next(self._ids), name, wanted, exclusive, now_ms, end_ms, background=background, epoch=epoch,
                    broker=broker)
        replaced = self.conflicts(wanted, exclusive)
        for t in replaced:
            self.end(t, f"replaced by task {task.id} ({name})")
            t.replaced_by = task.id
        self.tasks[task.id] = task
        return task, replaced

    def end(self, task: Task, reason: str = DONE) -> None:
        if task.ended is None:
            task.ended = reason
        self.tasks.pop(task.id, None)

    def preempt(self, epoch: int) -> list[Task]:
        """End the tasks begun before the fall manager's latest fall (``epoch``: its count of
        falls): the reflex took their joints. Returns them."""
        stale = [t for t in self.tasks.values() if t.epoch < epoch]
        for t in stale:
            self.end(t, PREEMPTED)
        return stale

    def kill_all(self, reason: str) -> list[Task]:
        killed = list(self.tasks.values())
        for t in killed:
            self.end(t, reason)
        return killed

    def expire(self, now_ms: float) -> list[Task]:
        """End the timed tasks whose motion has played; returns them."""
        done = [t for t in self.tasks.values() if t.end_ms is not None and now_ms >= t.end_ms]
        for t in done:
            self.end(t)
        return done

    def rows(self) -> list[list]:
        return [t.row() for t in self.foreground()]
