r"""NAOqi's Smart Stiffness, for the head and the arms: a joint left still gets only the
stiffness it needs to stay where it was told, and its full stiffness back when it moves.

A position servo of stiffness :math:`s` holds a load :math:`\tau` with an error
:math:`e = \tau / (k s)`: a joint that has had no new command for ``STILL_MS`` and is held by no
task has its stiffness lowered by ``STEP`` a cycle while :math:`|e|` stays under ``LOW_ERR``,
down to ``FLOOR`` of the stiffness it was given, and raised again at once when :math:`|e|` passes
``HIGH_ERR``. A task on the joint (any motion) gives it the stiffness it was given back first.

Off by default here (on in NAOqi): the simulated servos are springs whose sag at a lower
stiffness would change what every benchmark measured; ``setSmartStiffnessEnabled(True)`` turns
it on. The legs are left alone: their stiffness is the walk's and the fall manager's business.

A joint it has lowered is its own: it holds a background task on that joint's stiffness (see
:mod:`.tasks`). A stiffness command of anyone else (setStiffnesses, a posture move) replaces
that task: the user's stiffness is the joint's from then on, the one Smart Stiffness lowers
from after the joint has again been still for ``STILL_MS``. After a fall it forgets what it
was given: the fall manager set the stiffness.
"""
from __future__ import annotations

from zenoqi.shared_memory import keys as K

from .bus import MotionBus
from .tasks import STIFFNESS, Task, resources

JOINTS = ("HeadYaw", "HeadPitch", "LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw",
          "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw")
STILL_MS = 1000.0
STEP = 0.02
FLOOR = 0.3
LOW_ERR, HIGH_ERR = 0.01, 0.03


class SmartStiffness:
    def __init__(self, bus: MotionBus) -> None:
        self.bus = bus
        self.enabled = False
        #: joints lowered now: the stiffness each was given
        self.given: dict[str, float] = {}
        self._tasks: dict[str, Task] = {}  # joint: the background task that owns its stiffness
        self._command: dict[str, tuple[float, float]] = {}  # joint: (commanded angle, since [ms])

    def set_enabled(self, enable: bool) -> None:
        self.enabled = bool(enable)
        if not self.enabled:
            self._restore(list(self.given))

    def cycle(self) -> None:
        if not self.enabled:
            return
        if self.bus.fall_state() != "Monitoring":  # the fall manager's stiffness now
            self.given.clear()
            self._tasks.clear()
            return
        for j, task in list(self._tasks.items()):
            if not task.running:
                del self._tasks[j]
                if task.replaced_by is not None:  # someone's stiffness command: the joint's now
                    self.given.pop(j, None)
                    self._command.pop(j, None)   # and it is still again only after STILL_MS
        snap, now = self.bus.snapshot, self.bus.snapshot.time_ms
        busy = {j for t in self.bus.busy(JOINTS) for j in t.joints}
        self._restore([j for j in self.given if j in busy])
        for j in JOINTS:
            target = snap.value(K.joint_position_actuator(j))
            last = self._command.get(j)
            if last is None or abs(last[0] - target) > 1e-6:
                self._command[j] = (target, now)
                continue
            s = snap.stiffness(j)
            if j in busy or now - last[1] < STILL_MS or (s <= 0.0 and j not in self.given):
                continue
            given = self.given.setdefault(j, s)
            err = abs(snap.value(K.joint_position_sensor(j)) - target)
            if err > HIGH_ERR:
                new = given
            elif err < LOW_ERR:
                new = max(FLOOR * given, s - STEP)
            else:
                continue
            if abs(new - s) > 1e-6:
                self.bus.send(self._own(j), [K.hardness_command(j, [[new, now + self.bus.period_ms]])])

    def _own(self, joint: str) -> Task:
        task = self._tasks.get(joint)
        if task is None or not task.running:
            task = self._tasks[joint] = self.bus.start("smartStiffness", resources([joint], STIFFNESS),
                                                       background=True)
        return task

    def _restore(self, joints: list[str]) -> None:
        """The stiffness given back, where no other task owns it (one that does sets its own)."""
        now = self.bus.snapshot.time_ms
        for j in joints:
            given = self.given.pop(j)
            if self.bus.yields_to(resources([j], STIFFNESS)):
                continue
            task = self._own(j)
            self.bus.send(task, [K.hardness_command(j, [[given, now]])])
            self.bus.end(task)
            del self._tasks[j]
