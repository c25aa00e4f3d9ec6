"""What ALMotion's parts may do to the world, and read of it: the one interface between the
parts (joints, postures, walk) and the shell that owns the I/O.

The shell builds one :class:`MotionBus` and hands it to every part; a part never touches the
Zenoh session, the lock or another part's attributes.

Who may write a joint is enforced here, at the send: :meth:`MotionBus.send` takes the task the
commands belong to and refuses a key the task does not own; what a task sends once it has
ended, or once a fall began after it, is dropped. Two writers go without a task, each by a
named path: the fall manager's reflex (``FallGuard``'s own send, under the same
:attr:`MotionBus.reflex_lock`; it owns every joint while it runs) and the hold of joints
nobody owns (:meth:`MotionBus.hold`: a task ended or replaced, the safe state).
"""
from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any

from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import MotionRefused

from .snapshot import Snapshot
from .tasks import DONE, POSITION, Task, TaskArbiter, resource_of

#: how long a call made before ALMotion's first DCM frame waits for it before it is refused
#: (a script started with the stack; a DCM that is not there at all is said so after this)
FIRST_FRAME_WAIT_S = 2.0


class OwnershipError(MotionRefused):
    """A part sent a command for a resource its task does not own (a bug in that part)."""


class MotionBus:
    def __init__(self, send: Callable[[list], None], insert: Callable[[dict], None],
                 event: Callable[[str, Any], None], cond: threading.Condition, timeout_s: float,
                 period_ms: float, reflex_lock: threading.Lock | None = None, *,
                 latest: Callable[[], Snapshot] | None = None, blind: Callable[[], str | None] | None = None,
                 fall_state: Callable[[], str] | None = None, falls: Callable[[], int] | None = None,
                 posted: Callable[[], int] | None = None) -> None:
        """The shell's I/O (``send`` to the DCM, ``insert`` into ALMemory, ``event``), its lock
        (``cond``), and what it knows that the parts must ask: ``latest`` (the frame and pose
        as they are now, not a cycle behind), ``blind`` (why the robot is in the safe state, or
        None), ``fall_state`` and ``falls`` (the fall manager's state and its count of falls),
        ``posted`` (the id of the posted call being served, 0 if none: its tasks carry it)."""
        self.send_raw, self.insert, self.event = send, insert, event
        #: held by the fall check while it decides and sends a reflex: no part's command can
        #: slip in after the reflex's (a stiff leg after the cut) once the fall is decided
        self.reflex_lock = reflex_lock or threading.Lock()
        self.cond = cond
        self.timeout_s = timeout_s
        self.period_ms = period_ms
        #: the last cycle's snapshot: what a motion plans on (angles and time of one frame)
        self.snapshot = Snapshot()
        self.latest: Callable[[], Snapshot] = latest or (lambda: self.snapshot)
        self.tasks = TaskArbiter()
        self.blind: Callable[[], str | None] = blind or (lambda: None)
        self.fall_state: Callable[[], str] = fall_state or (lambda: "Monitoring")
        #: a task begun before the latest fall is over, even before the cycle sees the fall
        self.falls: Callable[[], int] = falls or (lambda: 0)
        self.posted: Callable[[], int] = posted or (lambda: 0)

    # -- what may move now ------------------------------------------------------------------
    def refuse_if_blind(self, what: str) -> None:
        """No motion without frames: in the safe state, nor before the first frame (a plan from
        a robot not yet read would start from zero angles: a jump)."""
        if (why := self.blind()) is not None:
            raise MotionRefused(f"ALMotion.{what}: refused in the safe state: {why}")
        if not self._first_frame():
            raise MotionRefused(f"ALMotion.{what}: refused: no sensor frame from the DCM yet "
                                f"(waited {FIRST_FRAME_WAIT_S:g} s)")

    def read(self, what: str) -> Snapshot:
        """The snapshot a query answers from; refused before the first DCM frame (a robot not yet
        read has no angles to give, and zeros would be a made-up posture)."""
        if not self._first_frame():
            raise MotionRefused(f"ALMotion.{what}: no sensor frame from the DCM yet: nothing to read "
                                f"(waited {FIRST_FRAME_WAIT_S:g} s)")
        return self.snapshot

    def _first_frame(self) -> bool:
        """Whether the cycle has read the robot, waiting up to :data:`FIRST_FRAME_WAIT_S` for
        it (the lock is released while waiting: the cycle takes it to read the frame)."""
        if self.snapshot.values:
            return True
        with self.cond:
            return self.cond.wait_for(lambda: bool(self.snapshot.values), FIRST_FRAME_WAIT_S)

    def refuse_if_reflex(self, what: str) -> None:
        if self.fall_state() == "Falling":
            raise MotionRefused(f"ALMotion.{what}: the fall manager's reflex is running")

    def check_joint_command(self, what: str) -> None:
        """NAOqi's rule for joint commands: accepted on limp joints (they just do not move) and
        after a fall; refused without frames and while the reflex runs (it owns the joints)."""
        self.refuse_if_blind(what)
        self.refuse_if_reflex(what)

    def check_can_move(self, what: str, joints: list[str] | None = None, get_up: bool = False) -> None:
        """A motion needs frames, a fall manager watching (not falling, not fallen: ``get_up``,
        goToPosture's, is the one move made from Fallen, as NAOqi's) and stiff joints."""
        self.refuse_if_blind(what)
        state = self.fall_state()
        if state != "Monitoring" and not (get_up and state == "Fallen"):
            raise MotionRefused(f"ALMotion.{what}: motion refused, the fall manager is in state {state}; "
                                "put the robot back on its feet first")
        limp = self.snapshot.limp(joints or [])
        if limp:
            raise MotionRefused(
                f"ALMotion.{what}: joints {', '.join(limp[:6])}{'...' if len(limp) > 6 else ''} are limp "
                "(stiffness 0): call wakeUp or setStiffnesses first"
            )

    # -- commands and tasks -------------------------------------------------------------------
    def send(self, task: Task, cmds: list) -> None:
        """``task``'s commands. Each must write a resource the task owns, else
        :class:`OwnershipError` and nothing is sent. Dropped whole when the task has ended, when
        a fall began after it (the reflex owns the joints from the frame it decided in, before
        the cycle has ended the parts' tasks) and while the reflex runs."""
        if not cmds:
            return
        for c in cmds:
            try:
                r = resource_of(c)
            except ValueError as exc:
                raise OwnershipError(f"ALMotion: task {task.id} ({task.name}): {exc}") from None
            if r not in task.resources:
                raise OwnershipError(f"ALMotion: task {task.id} ({task.name}) does not own {r[0]}/{r[1]}")
        with self.reflex_lock:
            if task.running and task.epoch == self.falls() and self.fall_state() != "Falling":
                self.send_raw(cmds)

    # -- who holds what -------------------------------------------------------------------------
    def busy(self, joints: list[str] | tuple[str, ...], kind: str | None = None) -> list[Task]:
        """The tasks a user sees that hold any of ``joints`` (its ``kind`` of resource only)."""
        return self.tasks.busy(joints, kind)

    def check_free(self, what: str, wanted: frozenset, exclusive: bool = False) -> None:
        """Refuse (:class:`MotionRefused`, naming the owner) what an exclusive task holds."""
        self.tasks.check(what, wanted, exclusive)

    def yields_to(self, wanted: frozenset) -> bool:
        """Whether a task a user sees holds any of ``wanted``: a background task must leave it."""
        return any(not t.background for t in self.tasks.conflicts(wanted))

    def planning(self) -> threading.Condition:
        """Hold while planning on one snapshot, booking and sending (``with bus.planning():``):
        no frame or cycle comes between. Re-entrant: an RPC may already hold it."""
        return self.cond

    def notify(self) -> None:
        """Wake the callers waiting on their tasks or on DCM time (the caller holds the lock)."""
        self.cond.notify_all()

    def stop_all(self, reason: str) -> None:
        """Every task ended with ``reason`` (their callers answered) and every joint held where
        it is: stopMove when not walking, the safe state."""
        self.tasks.kill_all(reason)
        self.publish_tasks()
        self.hold(list(K.BODY_JOINTS))
        self.cond.notify_all()

    def publish_tasks(self) -> None:
        self.insert({K.MOTION_TASKS: self.tasks.rows()})

    def start(self, name: str, wanted, end_ms: float | None = None, exclusive: bool = False,
              background: bool = False) -> Task:
        """A new task (see :class:`TaskArbiter`); the joints of tasks it replaced not taken over
        by it are held where they are, so no half-ended motion plays on."""
        task, replaced = self.tasks.start(name, wanted, self.snapshot.time_ms, end_ms, exclusive, background,
                                          self.falls(), 0 if background else self.posted())
        left = {j for t in replaced for j, kind in t.resources if kind == POSITION} - set(task.joints)
        if left:
            self.hold(sorted(left))
        if not background or any(not t.background for t in replaced):
            self.publish_tasks()
        return task

    def end(self, task: Task, reason: str = DONE) -> None:
        self.tasks.end(task, reason)
        if not task.background:
            self.publish_tasks()
        self.cond.notify_all()

    def hold(self, joints: list[str]) -> None:
        """These joints stay where the frame sees them (pending commands dropped): the one
        write without a task, so only of joints no task owns now (an owned one is its task's)."""
        owned = {j for t in self.tasks.tasks.values() for j, kind in t.resources if kind == POSITION}
        free = [j for j in joints if j not in owned and j != "RHipYawPitch"]
        if free:
            a = self.snapshot.angles(sensors=True)
            with self.reflex_lock:
                if self.fall_state() != "Falling":
                    self.send_raw([K.position_command(j, [[a[j], self.snapshot.time_ms]]) for j in free])

    def wait(self, task: Task, until_ms: float, what: str) -> None:
        """Block until DCM time reaches ``until_ms`` with ``task`` not ended by another, else
        raise :class:`MotionRefused` with the reason it was ended or the time-out."""
        timeout = self.timeout_s
        ok = self.cond.wait_for(lambda: self.snapshot.time_ms >= until_ms or task.ended not in (None, DONE), timeout)
        if task.ended not in (None, DONE):
            raise MotionRefused(f"ALMotion.{what}: {task.ended}")
        if not ok:
            raise MotionRefused(f"ALMotion.{what}: DCM time did not reach the end of the motion within {timeout:.0f} s")

    def wait_for(self, predicate: Callable[[], bool], timeout_s: float | None = None) -> bool:
        return self.cond.wait_for(predicate, self.timeout_s if timeout_s is None else timeout_s)
