"""ALMotion: the shell that wires the parts of motion and answers NAOqi's methods.

Parts, each with declared inputs (the per-cycle :class:`.snapshot.Snapshot` and what its
constructor is given) and outputs (through the :class:`.bus.MotionBus`):

- the **fall manager** (``fall_manager/``, hosted by its :class:`.fall_manager.guard.FallGuard`):
  every DCM frame's geometry, the detectors, the reflex, on the frame thread; a fall ends every
  motion task begun before it;
- the **task arbiter** (``tasks.py``): who commands which joint;
- **joint control** (``joints.py``), the **posture runner** (``postures/``) and the **walk**
  (``walk/``), each starting tasks and sending DCM timed commands built by ``commands.py``.

Every 20 ms on the latest DCM frame: the snapshot, the tasks a fall preempted ended, the walk's
two 10 ms steps, idle and Smart Stiffness, then the keys (``docs/THREADS.md``: which thread owns
what). Blocking methods wait on DCM time, so they work the same under the wall and the sim
clock. The ``@rpc`` methods only delegate.
"""
from __future__ import annotations

import logging
import threading
import time
from typing import Any

import zenoh

from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.codec import CodecError, decode
from zenoqi.shared_memory.errors import BadArgumentsError, MotionRefused
from zenoqi.shared_memory.motion import FRAME_ROBOT, FRAME_TORSO
from zenoqi.shared_memory.zconf import refuse_wide

from ..runtime.rpc import POSTED, RpcServer, rpc, rpc_methods, rpc_unlocked
from ..runtime.shell import Context, Service
from . import commands as dcm
from .bus import MotionBus
from .cartesian import frames as F
from .cartesian.control import CartesianControl
from .cartesian.wholebody import WholeBody
from .config import MotionConfig
from .fall_manager.guard import FallGuard
from .idle import BREATH, POSTURE, IdleControl
from .joints import JointControl, names, naoqi_names
from .postures.robot_posture import ALRobotPosture
from .postures.runner import PostureRunner
from .safe_state import SafeState
from .self_collision import CollisionProtection
from .smart_stiffness import SmartStiffness
from .snapshot import Snapshot
from .walk.controller import WALK_POSTURE, WalkController

log = logging.getLogger("zenoqi.motion")
#: wbGoToBalance says it fell short beyond this distance of the CoM from its target [m]
WB_REACHED_M = 0.01
#: wbGoToBalanceWithSpeed's shift at full speed [s] (the balancer's own ramp takes the CoM there smoothly)
WB_BALANCE_FASTEST_S = 1.0
#: postures on the feet (the only ones wakeUp and rest may end in)
ON_FEET = ("Stand", "StandInit", "StandZero", "Crouch")
#: the events ALMotion also tells a person of, when notifications are on (NAOqi's default)
NOTIFY = {K.EV_ROBOT_HAS_FALLEN: ("warning", "I have fallen."),
          K.EV_MOVE_FAILED: ("warning", "I cannot walk: {0}."),
          K.EV_SENSOR_FRAMES_LOST: ("error", "My sensors are silent: I stopped moving."),
          K.EV_CARTESIAN_OUT_OF_REACH: ("info", "I cannot reach that: {0[effector]} goes as near as it can.")}


#: why NAOqi's names ALMotion does not serve are not served (``not_served``)
NO_AVOIDANCE = "zenoqi's walk has no obstacle avoidance for it to configure"
NO_DIAGNOSIS = "zenoqi has no ALDiagnosis (device temperature and error reports) for it to act on"


class ALMotion(Service[MotionConfig]):
    name = "ALMotion"
    config_model = MotionConfig
    default_config = "motion.yaml"
    wants_frames = True
    #: the parts' interface to the world, built in start() (every part is built there too)
    bus: MotionBus
    urgent_methods = ("stopMove", "stopWalk", "killAll", "killMove", "killWalk", "killTask",
                      "killTasksUsingResources", "rest", "setFallManagerEnabled")
    not_served = {
        **dict.fromkeys(("setOrthogonalSecurityDistance", "getOrthogonalSecurityDistance",
                         "setTangentialSecurityDistance", "getTangentialSecurityDistance"), NO_AVOIDANCE),
        "getChainClosestObstaclePosition": "no obstacles are sensed",
        **dict.fromkeys(("setDiagnosisEffectEnabled", "getDiagnosisEffectEnabled"), NO_DIAGNOSIS),
        "animation": "NAOqi 2.8's undocumented player of .qianim animation files: zenoqi has none; play the "
                     "keyframes with angleInterpolation or angleInterpolationBezier",
    }

    def __init__(self, config: MotionConfig, stack, config_dir=None) -> None:
        super().__init__(config, stack, config_dir)
        for p in (config.wake_up_posture, config.rest_posture):
            if p not in ON_FEET:
                raise BadArgumentsError(f"wake_up/rest posture must be one of {ON_FEET}, got {p!r}")
        self.values: dict[str, Any] = {}
        #: ALRobotPose's latest state and when it came (monotonic s), replaced whole (the frame
        #: thread reads it without the service's lock)
        self._pose: tuple[dict[str, Any], float] | None = None
        self._frame_wall = 0.0
        self.awake = False
        self.exec_ns: list[int] = []
        self._decl: list = []
        self._posture_rpc: RpcServer | None = None  # ALRobotPosture's surface, from start()

    @property
    def snap(self) -> Snapshot:
        return self.bus.snapshot

    # -- shell hooks ---------------------------------------------------------------------
    def start(self, ctx: Context) -> None:
        super().start(ctx)
        cfg = self.config
        actuators = ctx.keys.actuators()
        self.notifications = True
        # the fall check runs on each DCM frame as it arrives (on_frame_unlocked); this lock of
        # its own orders its reflex commands against every other command (MotionBus.send)
        def command(cmds: list) -> None:
            ctx.command(actuators, cmds)
        reflex_lock = threading.Lock()
        self.fall = fall = FallGuard(cfg.fall_manager, reflex_lock, command, self._event)
        self.bus = bus = MotionBus(command, ctx.memory_insert, self._event, threading.Condition(ctx.lock),
                                   cfg.blocking_timeout_s, cfg.period_ms, reflex_lock, latest=self._latest,
                                   blind=lambda: self.safe.why, fall_state=lambda: fall.state, falls=lambda: fall.falls,
                                   posted=POSTED.get)
        self.collision = CollisionProtection()
        self.joints = JointControl(bus, dcm.JointLimits(), self.collision.check)
        self.postures = PostureRunner(bus, self.joints, cfg.posture_speed_fraction)
        self.walk = WalkController(bus, cfg.walk, fall.feet_placements, self.goToPosture, cfg.blocking_timeout_s)
        self.cartesian = CartesianControl(bus, self.joints, self.walk.position)
        self.smart = SmartStiffness(bus)
        self.wholebody = WholeBody(bus)
        self.safe = SafeState(bus, self.walk.abort, cfg.sensor_timeout_ms)
        self.idle = IdleControl(bus, self.joints.limits,
                                lambda: fall.state == "Monitoring" and self.safe.why is None and not self.walk.active)
        self._decl.append(ctx.z.declare_subscriber(ctx.keys.pose(), self._on_pose))
        self._decl.append(ctx.z.liveliness().declare_subscriber(ctx.keys.alive("DCM"), self._on_alive))
        self._heartbeat = ctx.publisher(ctx.keys.heartbeat(self.name), "command")
        # NAOqi's ALRobotPosture surface, answered here where the planner and the motion are
        self.posture = ALRobotPosture(self._latest, self.goToPosture, self.stopMove, self.postures.names,
                                      self.postures.apply, self.postures.set_max_tries)
        self._posture_rpc = RpcServer(ctx.z, ctx.keys.rpc(ALRobotPosture.name), ALRobotPosture.name,
                                      rpc_methods(self.posture), ctx.lock, workers=2,
                                      max_bytes=cfg.max_payload_bytes, urgent=("stopMove",))
        self._decl.append(ctx.z.liveliness().declare_token(ctx.keys.identity(ALRobotPosture.name, str(ctx.z.zid()))))
        self._decl.append(ctx.z.liveliness().declare_token(ctx.keys.alive(ALRobotPosture.name)))
        left = self._left_running()
        ctx.memory_insert({K.FM_ENABLED: self.fall.enabled, K.FM_STATE: self.fall.state, K.MOTION_SAFE_STATE: "",
                           K.MOTION_TASKS: [], K.WALK_ACTIVE: False})
        if left:  # a previous ALMotion died in a motion: its callers and listeners are told it ended
            log.warning("a previous ALMotion ended during %s: reported as failed", ", ".join(left))
            self._event(K.EV_MOVE_FAILED, [f"ALMotion restarted during {', '.join(left)}", "Restarted"])

    def _left_running(self) -> list[str]:
        """What a previous ALMotion left running, as its keys in ALMemory say (the walk, tasks);
        empty when ALMemory does not answer within half a second (it may be down too)."""
        found = self.ctx.memory_get([K.WALK_ACTIVE, K.MOTION_TASKS])
        tasks = found.get(K.MOTION_TASKS)
        left = [str(row[0]) for row in tasks if isinstance(row, list) and row] if isinstance(tasks, list) else []
        if not left and found.get(K.WALK_ACTIVE) is True:
            left = ["the walk"]
        return left

    def stop(self) -> None:
        if self._posture_rpc is not None:
            self._posture_rpc.close()
        for d in self._decl:
            try:
                d.undeclare()
            except Exception:
                pass

    def _on_pose(self, sample: zenoh.Sample) -> None:
        self.ctx.promote_thread()  # the fall check's pre-filter waits on the pose
        try:
            if why := refuse_wide(str(sample.key_expr), self.ctx.keys.pose()):
                raise CodecError(why)
            state = decode(sample.payload.to_bytes())
            if not isinstance(state, dict) or not isinstance(state.get("pose"), str):
                raise CodecError("pose state must be a map with a 'pose' string")
        except CodecError as exc:
            log.warning("dropped a bad pose message: %s", exc)
            return
        self._pose = (state, time.monotonic())  # one attribute, replaced whole

    def on_frame(self, frame: dict) -> None:
        values = frame.get("values")
        if isinstance(values, dict) and isinstance(frame.get("time"), (int, float)):
            self.frame, self.values = frame, values
            self._frame_wall = time.monotonic()

    def on_frame_unlocked(self, frame: dict) -> None:
        """The fall check, locked to the DCM's frames (fall_manager/guard.py): each frame is
        judged as it arrives and a reflex's commands leave at once, in time for the DCM's next
        write (ALMotion's 20 ms cycle would add up to a period of sampling delay). Not in the
        safe state: the cycle decides that."""
        values, t = frame.get("values"), frame.get("time")
        if self.safe.why is not None or not isinstance(values, dict) or not isinstance(t, (int, float)):
            return
        self.fall.on_frame(values, float(t) * 1000.0, self._fresh_pose(), self.walk.active, self.walk.landing(),
                           self.postures.floor_move)

    def _fresh_pose(self) -> dict[str, Any] | None:
        """ALRobotPose's latest state, or None when there is none within the pose timeout."""
        got = self._pose
        if got is None or time.monotonic() - got[1] > self.config.fall_manager.pose_timeout_s:
            return None
        return got[0]

    # -- the cycle -----------------------------------------------------------------------
    def _latest(self) -> Snapshot:
        """The latest frame and pose as they are now (what a query about the present reads)."""
        got, fresh = self._pose, self._fresh_pose()
        t = float(self.frame["time"]) * 1000.0 if self.frame is not None else 0.0
        return Snapshot(self.values, t, got[0] if got is not None else None, fresh is not None)

    def _take_snapshot(self) -> Snapshot:
        self.bus.snapshot = snap = self._latest()
        self.bus.notify()  # a call made before the first frame waits for one
        return snap

    def _on_alive(self, sample: zenoh.Sample) -> None:
        """The DCM's liveliness: gone, it is the safe state at once, on either clock (under the
        sim clock no tick would come to notice the gap: blocking callers would wait on a time
        that stands still)."""
        if str(sample.key_expr) != self.ctx.keys.alive("DCM") or sample.kind != zenoh.SampleKind.DELETE:
            return
        with self.ctx.lock:
            try:
                self.safe.enter("the DCM is gone")
            except zenoh.ZError as exc:  # this session is closing (the stack stops): nothing to tell
                log.debug("safe state not said: %s", exc)

    def step(self, cycle: int, t: float) -> None:
        self._heartbeat.put(b"")  # every cycle, blind or not: the DCM's watchdog listens
        if self.frame is None:
            return
        if self.stack.clock == "wall":
            if self.safe.watch((time.monotonic() - self._frame_wall) * 1000.0):
                return
        else:
            self.safe.leave()  # a tick came: the DCM is there
        snap = self._take_snapshot()
        if not self.fall.judged and not self._judge_start(snap):
            return
        # the fall check ran on each frame since the last cycle (on_frame_unlocked): take up the
        # falls it began, by their count (one may have come and gone to Fallen since the last
        # cycle; the bus has dropped their tasks' commands since)
        decide_ns = self.fall.decide_ns
        ended = self.bus.tasks.expire(snap.time_ms)
        if self.fall.new_falls():
            ended += self.bus.tasks.preempt(self.fall.falls)  # the reflex owns the joints now
            self.awake = False
        if ended:
            self.bus.publish_tasks()
        self.walk.cycle()
        self.idle.cycle()
        self.smart.cycle()
        self.wholebody.cycle()
        self.ctx.memory_insert({**self.fall.keys(decide_ns), **self.wholebody.keys()})
        self.exec_ns.append(decide_ns)
        if len(self.exec_ns) > 2000:
            del self.exec_ns[:1000]
        self.bus.cond.notify_all()

    def _judge_start(self, snap: Snapshot) -> bool:
        """The first cycles: the fall manager judges how it finds the robot (False while a pose
        is awaited: nothing is commanded before the robot is known)."""
        verdict = self.fall.judge_start(snap.raw_pose if snap.pose_fresh else None, snap.value(K.inertial("AngleX")),
                                        snap.value(K.inertial("AngleY")), snap.time_ms)
        if verdict is None:
            return False
        # a restarted ALMotion finds the robot stiff or not: robotIsWakeUp says what is so
        self.awake = verdict == "Monitoring" and min(snap.stiffness(j) for j in names("Body")) >= 0.5
        return True

    def _event(self, name: str, value: Any) -> None:
        """Raise an event, and tell a person of it when it is one to tell (setEnableNotifications)."""
        self.ctx.raise_event(name, value)
        if self.notifications and name in NOTIFY:
            severity, text = NOTIFY[name]
            detail = value[0] if isinstance(value, list) and value else value  # {0[key]} for a map
            self.ctx.raise_event(K.EV_NOTIFICATION_ADDED, {"message": text.format(detail), "severity": severity,
                                                           "source": name})

    # -- stiffness ------------------------------------------------------------------------
    @rpc
    def setStiffnesses(self, names: str | list[str], stiffnesses: float | list[float]) -> None:
        """Stiffness of joints or chains at once (0..1)."""
        self.joints.set_stiffnesses(names, stiffnesses)

    @rpc
    def setSmartStiffnessEnabled(self, enable: bool) -> None:
        """Head and arms left still get only the stiffness they need (off by default here)."""
        self.smart.set_enabled(enable)

    @rpc
    def getSmartStiffnessEnabled(self) -> bool:
        return self.smart.enabled

    @rpc
    def getStiffnesses(self, names: str | list[str]) -> list[float]:
        return self.joints.get_stiffnesses(names)

    @rpc
    def stiffnessInterpolation(self, names: str | list[str], stiffnessLists: Any, timeLists: Any) -> None:
        """Blocking stiffness trajectories: one list per joint (or one for all)."""
        self.joints.stiffness_interpolation(names, stiffnessLists, timeLists)

    # -- joints ----------------------------------------------------------------------------
    @rpc_unlocked
    def setAngles(self, names: str | list[str], angles: float | list[float], fractionMaxSpeed: float) -> None:
        """Non-blocking: each joint to its angle at ``fractionMaxSpeed`` of its maximum speed."""
        self.joints.set_angles(names, angles, fractionMaxSpeed, True, "setAngles")

    @rpc_unlocked
    def changeAngles(self, names: str | list[str], changes: float | list[float], fractionMaxSpeed: float) -> None:
        """Non-blocking: add ``changes`` to the current commanded angles."""
        self.joints.set_angles(names, changes, fractionMaxSpeed, False, "changeAngles")

    @rpc_unlocked
    def angleInterpolation(
        self, names: str | list[str], angleLists: Any, timeLists: Any, isAbsolute: bool = True
    ) -> None:
        """Blocking: joint trajectories through ``angleLists`` at ``timeLists`` [s]."""
        self.joints.angle_interpolation(names, angleLists, timeLists, isAbsolute)

    @rpc_unlocked
    def angleInterpolationWithSpeed(self, names: str | list[str], targetAngles: float | list[float],
                                    maxSpeedFraction: float) -> None:
        """Blocking setAngles."""
        self.joints.set_angles(names, targetAngles, maxSpeedFraction, True, "angleInterpolationWithSpeed", wait=True)

    @rpc_unlocked
    def angleInterpolationBezier(self, jointNames: str | list[str], times: Any, controlPoints: Any) -> None:
        """Blocking: joint trajectories as Choregraphe's Bezier keys ([angle, handle in, handle out])."""
        self.joints.angle_interpolation_bezier(jointNames, times, controlPoints)

    @rpc
    def getAngles(self, names: str | list[str], useSensors: bool) -> list[float]:
        return self.joints.get_angles(names, useSensors)

    @rpc
    def getLimits(self, name: str | list[str]) -> list[list[float]]:
        """Per joint: [min angle, max angle, max velocity, max torque] as in NAOqi."""
        return self.joints.limits_of(name)

    @rpc
    def getBodyNames(self, name: str) -> list[str]:
        """NAOqi 2.8's on a V6: RHipYawPitch listed ("RLeg" 6 names, "Body" 26)."""
        return naoqi_names(name)

    @rpc
    def openHand(self, handName: str) -> None:
        self.joints.hand(handName, 1.0)

    @rpc
    def closeHand(self, handName: str) -> None:
        self.joints.hand(handName, 0.0)

    @rpc
    def getJointNames(self, name: str) -> list[str]:
        """As getBodyNames."""
        return naoqi_names(name)

    @rpc
    def getSensorNames(self) -> list[str]:
        """The robot's sensors as the DCM reports them (device and value, e.g. LFoot/FSR/FrontLeft)."""
        pre, post = K.DEV + "/", "/Sensor/Value"
        return sorted(k[len(pre):-len(post)] for k in self.values if k.startswith(pre) and k.endswith(post))

    @rpc
    def getRobotConfig(self) -> list[list]:
        """NAOqi's [[names], [values]] of the robot's configuration."""
        return [["Model Type", "Robot Type", "Body Version", "Head Version", "Legs", "Arms", "Hands"],
                ["naoH25", "Nao", "V6", "V6", "Legs", "Arms", "Hands"]]

    @rpc
    def setPushRecoveryEnabled(self, enable: bool) -> None:
        if enable:
            raise BadArgumentsError("ALMotion.setPushRecoveryEnabled: not supported: zenoqi's walk has no push "
                                    "recovery yet (the fall manager protects a robot that cannot recover)")

    @rpc
    def getPushRecoveryEnabled(self) -> bool:
        return False

    @rpc
    def setExternalCollisionProtectionEnabled(self, name: str, enable: bool) -> None:
        if enable:
            raise BadArgumentsError("ALMotion.setExternalCollisionProtectionEnabled: not supported: the NAO has "
                                    "no obstacle sensing zenoqi models for it (no sonar avoidance)")

    @rpc
    def getExternalCollisionProtectionEnabled(self, name: str) -> bool:
        return False

    # -- tasks ------------------------------------------------------------------------------
    @rpc
    def setCollisionProtectionEnabled(self, pChainName: str, pEnable: bool) -> bool:
        """Self-collision protection of the arms ("Arms", "LArm", "RArm"): a joint or Cartesian
        command that would drive an arm into the body is refused. On by default."""
        return self.collision.set(pChainName, pEnable)

    @rpc
    def getCollisionProtectionEnabled(self, pChainName: str) -> bool:
        return self.collision.get(pChainName)

    @rpc
    def isCollision(self, pChainName: str) -> str:
        """"none", or which parts the chain's arms touch now (measured angles)."""
        return self.collision.state(pChainName, self.snap.angles(sensors=True))

    @rpc
    def getTaskList(self) -> list[list]:
        """NAOqi's: the running motion tasks, each [name, motion id, broker task id (the posted
        call's id; 0 when not posted), priority, resources, removed on collision]."""
        return self.bus.tasks.rows()

    @rpc
    def killTask(self, motionTaskID: int) -> bool:
        """End one task (a walk stops in double support); False when no such task runs."""
        task = self.bus.tasks.tasks.get(motionTaskID)
        if task is None or task.background:
            return False
        if task is self.walk.task:
            return self.walk.stop()
        self.bus.end(task, f"killed by killTask({motionTaskID})")
        self.bus.hold([j for j in task.joints])
        return True

    @rpc
    def areResourcesAvailable(self, resourceNames: list[str]) -> bool:
        """Whether no task holds any of these joints (names or chains)."""
        return not self.bus.tasks.busy(names(resourceNames))

    @rpc
    def killTasksUsingResources(self, resourceNames: list[str]) -> None:
        for t in self.bus.tasks.busy(names(resourceNames)):
            self.killTask(t.id)

    @rpc
    def killAll(self) -> None:
        """End every task: the walk stops in double support, the other joints stay where they are."""
        self.walk.stop()
        walk = self.walk.task
        for t in self.bus.tasks.foreground():
            if t is not walk:
                self.bus.end(t, "killed by killAll")
                self.bus.hold(t.joints)

    @rpc
    def killMove(self) -> None:
        """NAOqi's emergency stop of the walk (here the same stop in double support as stopMove)."""
        self.walk.stop()

    # -- wake up, rest, postures -----------------------------------------------------------------
    @rpc
    def wakeUp(self) -> None:
        """Stiffness on, then StandInit (from Crouch or any posture on the feet)."""
        self.bus.check_can_move("wakeUp")
        self.joints.stiffness_interpolation("Body", [1.0], [self.config.wake_up_s])
        self.awake = True
        self.ctx.raise_event(K.EV_ROBOT_IS_WAKE_UP, True)
        self.goToPosture(self.config.wake_up_posture, 0.6)

    @rpc
    def rest(self) -> None:
        """To the rest posture (Crouch), the arms down by the knees, then every joint limp;
        returns once the frames say limp (postures/runner.py)."""
        self.postures.rest(self.config.rest_posture, walking=self.walk.active)
        self.awake = False
        self.ctx.raise_event(K.EV_ROBOT_IS_WAKE_UP, False)

    @rpc
    def robotIsWakeUp(self) -> bool:
        return self.awake

    @rpc
    def goToPosture(self, postureName: str, maxSpeedFraction: float) -> bool:
        """Blocking: to a predefined posture, planned from the current one (ALRobotPose's pose)
        through the posture graph (``postures/``). False when a keyframed move ends elsewhere."""
        return self.postures.go(postureName, maxSpeedFraction, walking=self.walk.active)

    @rpc
    def getPostureList(self) -> list[str]:
        return self.postures.names

    # -- the walk ---------------------------------------------------------------------------
    @rpc
    def move(self, x: float, y: float, theta: float, moveConfig: Any = None) -> None:
        """Walk at (x [m/s], y [m/s], theta [rad/s]) in the robot frame until told otherwise;
        speeds beyond the move config's reach are clipped; (0, 0, 0) stops."""
        self.walk.move(x, y, theta, moveConfig)

    @rpc
    def moveToward(self, x: float, y: float, theta: float, moveConfig: Any = None) -> None:
        """move with each speed as a fraction of its maximum, in [-1, 1] (and a "Frequency")."""
        self.walk.move_toward(x, y, theta, moveConfig)

    @rpc
    def moveTo(self, x: Any, y: Any = None, theta: float | None = None, moveConfig: Any = None) -> bool:
        """Blocking: walk to (x, y, theta) given in the robot frame now, or through a list of
        such targets (``moveTo(controlPoints[, moveConfig])``). True when reached by the
        odometry, False when stopped (stopMove) or preempted by the fall manager."""
        if isinstance(x, (list, tuple)):  # moveTo(controlPoints, moveConfig)
            if theta is not None or moveConfig is not None:
                raise BadArgumentsError("ALMotion.moveTo: with a list of targets, the only other argument is the "
                                        "moveConfig")
            return self.walk.move_to(x, y)
        if isinstance(moveConfig, (int, float)) and not isinstance(moveConfig, bool):
            raise BadArgumentsError("ALMotion.moveTo: the time-constrained moveTo(x, y, theta, time) is not "
                                    "supported: the walk goes at its own speed (give a moveConfig instead)")
        return self.walk.move_to([[x, y, theta]], moveConfig)

    @rpc
    def moveAlong(self, trajectory: Any) -> bool:
        """Blocking: along a "Holonomic" Line or Circle trajectory, or a "Composed" list of them."""
        return self.walk.move_along(trajectory)

    @rpc
    def walkTo(self, x: Any, y: Any = None, theta: float | None = None, moveConfig: Any = None) -> bool:
        """NAOqi's deprecated name of moveTo."""
        return self.moveTo(x, y, theta, moveConfig)

    @rpc
    def setWalkTargetVelocity(self, x: float, y: float, theta: float, frequency: float,
                              moveConfig: Any = None) -> None:
        """NAOqi's deprecated moveToward with the step frequency (0..1) as an argument."""
        config = list(moveConfig or []) + [["Frequency", frequency]]
        self.walk.move_toward(x, y, theta, config, "setWalkTargetVelocity")

    @rpc
    def stopMove(self) -> None:
        """Stop the walk in double support (or, not walking, every task, joints held where they are)."""
        if not self.walk.stop():
            self.bus.stop_all("stopped by stopMove")

    @rpc
    def moveIsActive(self) -> bool:
        return self.walk.active

    @rpc
    def walkIsActive(self) -> bool:
        """NAOqi's deprecated name of moveIsActive."""
        return self.walk.active

    @rpc
    def waitUntilMoveIsFinished(self) -> None:
        """Blocking until the walk has ended (at once when none runs)."""
        self.walk.wait(self.config.blocking_timeout_s)

    @rpc
    def waitUntilWalkIsFinished(self) -> None:
        """NAOqi's deprecated name of waitUntilMoveIsFinished."""
        self.walk.wait(self.config.blocking_timeout_s)

    @rpc
    def stopWalk(self) -> None:
        """NAOqi's deprecated name of stopMove."""
        self.stopMove()

    @rpc
    def killWalk(self) -> None:
        """NAOqi's deprecated name of killMove."""
        self.walk.stop()

    @rpc
    def getRobotPosition(self, useSensors: bool = False) -> list[float]:
        """The robot's [x, y, theta] in the odometry frame: the commanded feet (useSensors
        false), or the measured legs and the inertial heading (true)."""
        return self.walk.position(useSensors)

    @rpc
    def getRobotVelocity(self) -> list[float]:
        return self.walk.velocity()

    @rpc
    def getNextRobotPosition(self) -> list[float]:
        """Where the robot will be when the walk ends (odometry frame)."""
        return self.walk.next_position()

    @rpc
    def getFootSteps(self) -> list:
        return self.walk.foot_steps()

    @rpc
    def setFootSteps(self, legName: Any, footSteps: Any, timeList: Any, clearExisting: bool) -> None:
        """Non-blocking: walk these steps ([x, y, theta] of each leg in the other foot's frame,
        ending at the times given [s]), then stop."""
        self.walk.foot_steps_set(legName, footSteps, timeList, None, clearExisting, "setFootSteps")

    @rpc
    def setFootStepsWithSpeed(self, legName: Any, footSteps: Any, fractionMaxSpeed: Any, clearExisting: bool) -> None:
        """setFootSteps with each step at a fraction of the fastest step."""
        f = (
            fractionMaxSpeed[0]
            if isinstance(fractionMaxSpeed, (list, tuple)) and fractionMaxSpeed
            else fractionMaxSpeed
        )
        self.walk.foot_steps_set(legName, footSteps, None, f, clearExisting, "setFootStepsWithSpeed")

    @rpc
    def moveInit(self) -> None:
        """NAOqi: the walk's initial posture (StandInit), blocking."""
        self.goToPosture(WALK_POSTURE, 0.6)

    @rpc
    def walkInit(self) -> None:
        """NAOqi's deprecated name of moveInit."""
        self.moveInit()

    @rpc
    def setMoveArmsEnabled(self, leftArmEnable: bool, rightArmEnable: bool) -> None:
        if leftArmEnable or rightArmEnable:
            raise BadArgumentsError("ALMotion.setMoveArmsEnabled: not supported: zenoqi's walk does not swing "
                                    "the arms (they hold still; setMoveArmsEnabled(False, False) is what it does)")

    @rpc
    def getMoveArmsEnabled(self, chainName: str = "Arms") -> bool:
        names(chainName)
        return False  # the walk never moves the arms

    @rpc
    def setWalkArmsEnabled(self, leftArmEnable: bool, rightArmEnable: bool) -> None:
        """NAOqi's deprecated name of setMoveArmsEnabled."""
        self.setMoveArmsEnabled(leftArmEnable, rightArmEnable)

    @rpc
    def getWalkArmsEnabled(self) -> list[bool]:
        """NAOqi's deprecated getter: [left, right]."""
        return [False, False]

    @rpc
    def getMoveConfig(self, config: str = "Default") -> list[list[Any]]:
        """NAOqi's [[name, value], ...]: the walk's defaults ("Default"), or the bounds each
        setting may take ("Min", "Max")."""
        return self.walk.move_config(config)

    @rpc
    def getFootGaitConfig(self, config: str = "Default") -> list[list[Any]]:
        """NAOqi's deprecated name of getMoveConfig."""
        return self.getMoveConfig(config)

    # -- idle ---------------------------------------------------------------------------------------
    @rpc
    def setIdlePostureEnabled(self, chainName: str, enable: bool) -> None:
        """A free chain goes back slowly to its reference posture (Body, Arms, LArm, RArm, Head)."""
        self.idle.set_mode(chainName, POSTURE, bool(enable), "setIdlePostureEnabled")

    @rpc
    def getIdlePostureEnabled(self, chainName: str) -> bool:
        return self.idle.enabled(chainName, POSTURE, "getIdlePostureEnabled")

    @rpc
    def setBreathEnabled(self, chainName: str, enable: bool) -> None:
        """A free chain sways slowly, as breathing (setBreathConfig's Bpm and Amplitude)."""
        self.idle.set_mode(chainName, BREATH, bool(enable), "setBreathEnabled")

    @rpc
    def getBreathEnabled(self, chainName: str) -> bool:
        return self.idle.enabled(chainName, BREATH, "getBreathEnabled")

    @rpc
    def setBreathConfig(self, config: Any) -> None:
        """[["Bpm", 5..30], ["Amplitude", 0..1]]; the amplitude is clipped to what the Bpm allows."""
        self.idle.set_config(config)

    @rpc
    def getBreathConfig(self) -> list[list[Any]]:
        return self.idle.get_config()

    # -- fall manager ----------------------------------------------------------------------
    @rpc
    def setFallManagerEnabled(self, enable: bool) -> None:
        """NAOqi: turn the fall manager's reflex on or off (the detectors keep running)."""
        self.fall.enabled = bool(enable)
        self.ctx.memory_insert({K.FM_ENABLED: self.fall.enabled})

    @rpc
    def getFallManagerEnabled(self) -> bool:
        return self.fall.enabled

    @rpc
    def getFallManagerState(self) -> dict[str, Any]:
        """Everything the fall manager decided in the last cycle."""
        return self.fall.summary(self.snap.pose)

    @rpc
    def getSupportPolygon(self, space: int = FRAME_ROBOT, useSensorValues: bool = True) -> list[list[float]]:
        """The polygon of the feet in contact, in the ground frame (FRAME_ROBOT; others refused)."""
        if space != FRAME_ROBOT:
            raise BadArgumentsError("ALMotion.getSupportPolygon: only FRAME_ROBOT (2) is supported")
        return self.fall.support_polygon()

    @rpc_unlocked
    def getCOM(self, name: str = "Body", space: int = FRAME_TORSO, useSensorValues: bool = True) -> list[float]:
        """The whole-body CoM in FRAME_TORSO (0), FRAME_WORLD (1) or FRAME_ROBOT (2, z its height)."""
        if name != "Body":
            raise BadArgumentsError(f"ALMotion.getCOM: only 'Body' is supported, got {name!r}")
        return self.cartesian.com(space, useSensorValues)

    @rpc
    def updateTrackerTarget(self, pTargetPositionWy: float, pTargetPositionWz: float, pTimeSinceDetectionMS: int,
                            pUseOfWholeBody: bool) -> None:
        """Point the head at a target seen at torso-frame angles wy (pitch) and wz (yaw), as
        ALTracker feeds it; the whole-body variant needs the balancer on (it keeps the CoM over
        the feet while the head turns)."""
        if pUseOfWholeBody and not self.wholebody.balancing:
            raise MotionRefused("ALMotion.updateTrackerTarget: pUseOfWholeBody needs the whole-body balancer: "
                                "call wbEnable(True) and wbEnableBalanceConstraint(True, 'Legs') first")
        self.joints.set_angles("Head", [pTargetPositionWz, pTargetPositionWy], 0.5, True, "updateTrackerTarget")

    @rpc
    def getMass(self, name: str = "Body") -> float:
        """The mass [kg] of the robot ("Body") or of the links a chain or joint moves."""
        return self.cartesian.model.mass(None if name == "Body" else names(name))

    @rpc
    def getMotionCycleTime(self) -> int:
        """ALMotion's cycle [ms]."""
        return int(round(self.config.period_ms))

    # -- Cartesian control (the IK runs outside the service's lock: no cycle waits for it) ----------
    @rpc_unlocked
    def getPosition(self, name: str, space: int, useSensorValues: bool) -> list[float]:
        """An effector's Position6D [x, y, z, wx, wy, wz] in a space (FRAME_TORSO/WORLD/ROBOT)."""
        return self.cartesian.get_position(name, space, useSensorValues)

    @rpc_unlocked
    def getTransform(self, name: str, space: int, useSensorValues: bool) -> list[float]:
        """An effector's pose as 16 numbers, the 4x4 matrix row-major."""
        return self.cartesian.get_transform(name, space, useSensorValues)

    @rpc_unlocked
    def setPositions(self, effectorNames: str | list[str], frames: int | list[int], positions: Any,
                     fractionMaxSpeed: float, axisMasks: int | list[int]) -> None:
        """Non-blocking: effectors to Position6D targets (the mask's axes) at a fraction of speed.
        With the whole-body balancer on, a Torso target sets its height and orientation and the
        balancer places it over the feet (NAOqi's whole-body torso control)."""
        if not self.wholebody.balancing:
            self.cartesian.set_positions(effectorNames, frames, positions, fractionMaxSpeed, axisMasks)
            return
        items = self.cartesian.split(effectorNames, frames, positions, axisMasks)
        for name, frame, target, _mask in items:
            if name == "Torso":
                self._torso_to_balancer(frame, target)
        rest = [it for it in items if it[0] != "Torso"]
        if not rest:
            return
        names_l, frames_l, targets_l, masks_l = (list(c) for c in zip(*rest))
        self.cartesian.set_positions(names_l, frames_l, targets_l, fractionMaxSpeed, masks_l)
        for name, frame, target, mask in rest:  # held there as the torso moves (FRAME_ROBOT targets)
            if frame == FRAME_ROBOT and isinstance(target, (list, tuple)) and len(target) == 6:
                with self.ctx.lock:
                    self.wholebody.hold(name, F.transform_of([float(v) for v in target]), mask)

    def _torso_to_balancer(self, frame: Any, target: Any) -> None:
        """A Torso target of setPositions, while balancing: its height and orientation to the
        balancer, which places the torso over the feet."""
        if frame != FRAME_ROBOT:
            raise BadArgumentsError(f"ALMotion.setPositions: with the whole-body balancer on, a Torso target is "
                                    f"in FRAME_ROBOT (2), got {frame!r}")
        vals = dcm.finite(target if isinstance(target, (list, tuple)) else [], "setPositions", "Torso")
        if len(vals) != 6:
            raise BadArgumentsError(f"ALMotion.setPositions: a Torso target is a Position6D (6 numbers), "
                                    f"got {target!r}")
        with self.ctx.lock:
            self.wholebody.set_torso(F.transform_of(vals))

    # -- the whole-body balancer (NAOqi's wb* methods) ------------------------------------------------
    @rpc
    def wbEnable(self, isEnabled: bool) -> None:
        """The whole-body balancer on or off (``cartesian/wholebody.py``)."""
        self.wholebody.set_enabled(isEnabled)

    @rpc
    def wbFootState(self, stateName: str, supportLeg: str) -> None:
        """A foot's state: Fixed or Plane (kept where it is); Free is refused."""
        self.wholebody.set_foot_state(stateName, supportLeg)

    @rpc
    def wbEnableBalanceConstraint(self, isEnable: bool, supportLeg: str) -> None:
        """Keep the CoM over the support polygon of ``supportLeg`` (Legs, LLeg, RLeg)."""
        self.wholebody.set_balance(isEnable, supportLeg)

    @rpc
    def wbGoToBalance(self, supportLeg: str, duration: float) -> None:
        """Blocking: the CoM over ``supportLeg``'s sole (or between both) in ``duration`` seconds."""
        end = self.wholebody.go_to_balance(supportLeg, duration)
        self.bus.wait_for(lambda: self.bus.snapshot.time_ms >= end + 2 * self.config.period_ms)
        err = self.wholebody.error
        if err is not None and err > WB_REACHED_M:  # as NAOqi: as near as it can, and said
            log.warning("wbGoToBalance(%s): the CoM is %.3f m from the support's centre (a joint at its limit): "
                        "as near as the legs can", supportLeg, err)

    @rpc
    def wbGoToBalanceWithSpeed(self, supportLeg: str, fractionMaxSpeed: float) -> None:
        """NAOqi 2.8's undocumented form of wbGoToBalance: the CoM over ``supportLeg`` at a
        fraction of the fastest shift (``WB_BALANCE_FASTEST_S`` at 1.0)."""
        f = dcm.finite([fractionMaxSpeed], "wbGoToBalanceWithSpeed", "fractionMaxSpeed")[0]
        if not 0.0 < f <= 1.0:
            raise BadArgumentsError(f"ALMotion.wbGoToBalanceWithSpeed: fractionMaxSpeed must be in (0, 1], got {f}")
        self.wbGoToBalance(supportLeg, WB_BALANCE_FASTEST_S / f)

    @rpc
    def wbEnableEffectorControl(self, effectorName: str, isEnabled: bool) -> None:
        """Put Head, LArm or RArm under whole-body control (wbSetEffectorControl's targets)."""
        self.wholebody.set_effector_control(effectorName, isEnabled)

    @rpc
    def wbEnableEffectorOptimization(self, effectorName: str, isActive: bool) -> None:
        """An effector's target as a soft goal: an unreachable one is gone to as near as the
        arm can, said in the log, rather than refused."""
        self.wholebody.set_optimization(effectorName, isActive)

    @rpc_unlocked
    def wbSetEffectorControl(self, effectorName: str, targetCoordinate: Any) -> None:
        """Non-blocking: an arm's hand to [x, y, z], or the head to [wx, wy, wz], in FRAME_ROBOT,
        the balancer keeping the CoM over the feet."""
        vals = dcm.finite(targetCoordinate if isinstance(targetCoordinate, (list, tuple)) else [],
                          "wbSetEffectorControl", effectorName)
        if len(vals) != 3:
            raise BadArgumentsError(f"ALMotion.wbSetEffectorControl: {effectorName} takes 3 numbers "
                                    f"({'[wx, wy, wz]' if effectorName == 'Head' else '[x, y, z]'}), got "
                                    f"{targetCoordinate!r}")
        with self.ctx.lock:
            self.wholebody.check_effector_control(effectorName)
        target, mask = ([0.0, 0.0, 0.0, *vals], 56) if effectorName == "Head" else ([*vals, 0.0, 0.0, 0.0], 7)
        # hard or soft (wbEnableEffectorOptimization), out of reach it goes as near as it can, said
        self.cartesian.set_positions(effectorName, FRAME_ROBOT, target, 0.5, mask, "wbSetEffectorControl",
                                     nearest=True)
        with self.ctx.lock:
            self.wholebody.hold(effectorName, F.transform_of(target), mask)

    @rpc_unlocked
    def setTransforms(self, effectorNames: str | list[str], frames: int | list[int], transforms: Any,
                      fractionMaxSpeed: float, axisMasks: int | list[int]) -> None:
        """setPositions with each target a transform (12 or 16 numbers, row-major)."""
        self.cartesian.set_positions(effectorNames, frames, transforms, fractionMaxSpeed, axisMasks, "setTransforms")

    @rpc_unlocked
    def setPosition(self, chainName: str, space: int, position: list[float], fractionMaxSpeed: float,
                    axisMask: int) -> None:
        """NAOqi's deprecated one-effector setPositions, mapped to it as NAOqi did."""
        self.cartesian.set_positions(chainName, space, position, fractionMaxSpeed, axisMask, "setPosition")

    @rpc_unlocked
    def setTransform(self, chainName: str, space: int, transform: list[float], fractionMaxSpeed: float,
                     axisMask: int) -> None:
        """NAOqi's deprecated one-effector setTransforms, mapped to it as NAOqi did."""
        self.cartesian.set_positions(chainName, space, transform, fractionMaxSpeed, axisMask, "setTransform")

    @rpc_unlocked
    def changePosition(self, effectorName: str, space: int, positionChange: list[float], fractionMaxSpeed: float,
                       axisMask: int) -> None:
        """NAOqi's older relative setPositions: the change added to the current Position6D."""
        self.cartesian.set_positions(effectorName, space, positionChange, fractionMaxSpeed, axisMask,
                                     "changePosition", relative=True)

    @rpc_unlocked
    def changeTransform(self, effectorName: str, space: int, transform: list[float], fractionMaxSpeed: float,
                        axisMask: int) -> None:
        """NAOqi's older relative setTransforms: the transform applied before the current pose."""
        self.cartesian.set_positions(effectorName, space, transform, fractionMaxSpeed, axisMask,
                                     "changeTransform", relative=True)

    @rpc_unlocked
    def positionInterpolations(self, effectorNames: str | list[str], taskSpaces: int | list[int], paths: Any,
                               axisMasks: int | list[int], relativeTimes: Any) -> None:
        """Blocking: effectors along paths of Position6D targets, each reached at its time [s]."""
        self.cartesian.interpolations(effectorNames, taskSpaces, paths, axisMasks, relativeTimes)

    @rpc_unlocked
    def transformInterpolations(self, effectorNames: str | list[str], taskSpaces: int | list[int], paths: Any,
                                axisMasks: int | list[int], relativeTimes: Any) -> None:
        """positionInterpolations with transforms."""
        self.cartesian.interpolations(effectorNames, taskSpaces, paths, axisMasks, relativeTimes,
                                      "transformInterpolations")

    @rpc_unlocked
    def positionInterpolation(self, chainName: str, space: int, path: Any, axisMask: int, durations: Any,
                              isAbsolute: bool) -> None:
        """NAOqi's older one-effector form; a relative path adds to the current Position6D."""
        self.cartesian.interpolations(chainName, space, path, axisMask, durations, "positionInterpolation",
                                      relative=not isAbsolute)

    @rpc_unlocked
    def transformInterpolation(self, chainName: str, space: int, path: Any, axisMask: int, duration: Any,
                               isAbsolute: bool) -> None:
        self.cartesian.interpolations(chainName, space, path, axisMask, duration, "transformInterpolation",
                                      relative=not isAbsolute)

    @rpc
    def setEnableNotifications(self, enable: bool) -> None:
        """Whether a fall, a failed walk or silent sensors also raise
        ALNotificationManager/NotificationAdded with a sentence for a person (on by default)."""
        self.notifications = bool(enable)

    @rpc
    def areNotificationsEnabled(self) -> bool:
        return self.notifications

    @rpc
    def setMotionConfig(self, config: Any) -> None:
        """NAOqi's motion settings as [[name, value], ...]: ENABLE_FOOT_CONTACT_PROTECTION
        (no walk with the feet off the ground; on by default)."""
        known = {"ENABLE_FOOT_CONTACT_PROTECTION"}
        pairs = config if isinstance(config, (list, tuple)) else None
        if not pairs or not all(isinstance(p, (list, tuple)) and len(p) == 2 for p in pairs):
            raise BadArgumentsError(f"ALMotion.setMotionConfig: a list of [name, value] pairs, got {config!r}")
        for name, value in pairs:
            if name not in known:
                raise BadArgumentsError(
                    f"ALMotion.setMotionConfig: unknown setting {name!r}; known: {', '.join(sorted(known))}"
                )
            if not isinstance(value, bool):
                raise BadArgumentsError(f"ALMotion.setMotionConfig: {name} takes true or false, got {value!r}")
        for _name, value in pairs:
            self.walk.protect_foot_contact(value)

    @rpc
    def getSummary(self) -> str:
        return (f"ALMotion: awake={self.awake} fallManager={self.fall.state} "
                f"enabled={self.fall.enabled} pose={self.snap.pose} tasks={len(self.bus.tasks.foreground())}")
