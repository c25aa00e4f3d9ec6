"""The scheduler against a fake clock: deadlines, overruns, skipping, statistics."""
import pytest

from zenoqi.services.runtime.clock import Clock, SimClock
from zenoqi.services.runtime.scheduler import RingBuffer, Scheduler


class FakeClock(Clock):
    """Time moves only when someone sleeps or a step 'works' (advance)."""

    def __init__(self, wake_latency: float = 0.0) -> None:
        self.t = 0.0
        self.wake_latency = wake_latency
        self.once = 0.0  # extra latency for the next wake-up only
        self.sleeps: list[float] = []

    def now(self) -> float:
        return self.t

    def sleep_until(self, t: float) -> None:
        self.sleeps.append(t)
        if t > self.t:
            self.t = t + self.wake_latency + self.once
            self.once = 0.0

    def advance(self, dt: float) -> None:
        self.t += dt


def test_absolute_deadlines_do_not_drift():
    clock = FakeClock()
    sched = Scheduler(0.01, clock, perf=clock.now)
    sched.run(lambda k, t: clock.advance(0.004), max_cycles=100)
    assert clock.sleeps[:3] == [0.0, pytest.approx(0.01), pytest.approx(0.02)]
    assert clock.sleeps[99] == pytest.approx(0.99)  # no accumulated drift
    assert sched.stats.count == 100 and sched.stats.overruns == 0
    assert sched.stats.summary()["ExecP50Ms"] == pytest.approx(4.0)


def test_overrun_skips_missed_slots_without_burst():
    clock = FakeClock()
    sched = Scheduler(0.01, clock, perf=clock.now)
    starts = []

    def step(k, t):
        starts.append((k, round(t, 6)))
        clock.advance(0.025 if k == 2 else 0.001)

    sched.run(step, max_cycles=6)
    # cycle 2 ran from 0.02 to 0.045: slots 3 and 4 are skipped, next start is slot 5 at 0.05
    assert starts == [(0, 0.0), (1, 0.01), (2, 0.02), (5, 0.05), (6, 0.06), (7, 0.07)]
    assert sched.stats.overruns == 1 and sched.stats.skipped == 2


def test_late_wakeup_is_overrun_and_skipped():
    clock = FakeClock()
    sched = Scheduler(0.01, clock, perf=clock.now)
    seen = []

    def step(k, t):
        seen.append(k)
        if k == 1:
            clock.once = 0.015  # the next wake-up comes 1.5 periods late

    sched.run(step, max_cycles=4)
    assert sched.stats.overruns == 1
    assert 2 not in seen and seen[:2] == [0, 1]


def test_jitter_is_measured():
    clock = FakeClock(wake_latency=0.0003)
    sched = Scheduler(0.02, clock, perf=clock.now)
    sched.run(lambda k, t: None, max_cycles=10)
    s = sched.stats.summary()
    assert s["JitterP99Ms"] == pytest.approx(0.3, abs=1e-6) and s["Count"] == 10


@pytest.mark.parametrize("bad", [0, -1, float("nan"), float("inf")])
def test_bad_period(bad):
    with pytest.raises(ValueError, match="period"):
        Scheduler(bad, FakeClock())


def test_ring_buffer_keeps_last():
    rb = RingBuffer(3)
    for i in range(5):
        rb.add(i)
    assert sorted(rb.values().tolist()) == [2, 3, 4]


def _lockstep(step, cycles=3, ticks=6):
    """A 20 ms scheduler on the sim clock, fed 10 ms ticks the way the DCM sends them (tick
    n + 1 only once tick n is acked, or once the scheduler has run its cycles); the acks."""
    import threading
    acks: list[int] = []
    clock = SimClock(acks.append, timeout=1.0)
    sched = Scheduler(0.02, clock)
    ran = []

    def counted(k, t):
        ran.append(t)
        step(k, t, acks)

    th = threading.Thread(target=sched.run, args=(counted,), kwargs={"max_cycles": cycles})
    th.start()
    for n in range(ticks):
        clock.on_tick(n, n * 0.01)
        for _ in range(200):
            if acks and acks[-1] >= n or len(ran) == cycles:
                break
            threading.Event().wait(0.005)
    th.join(2)
    return acks


def test_sim_clock_steps_every_other_tick_and_acks_all():
    ran = []
    acks = _lockstep(lambda k, t, acks: ran.append(round(t, 3)))
    assert ran == [0.0, 0.02, 0.04]
    assert acks[:4] == [0, 1, 2, 3]


def test_sim_clock_acks_a_tick_only_after_the_step_that_ran_on_it():
    """Otherwise the DCM steps on before the step's commands reach it."""
    acked_when_run = []
    acks = _lockstep(lambda k, t, acks: acked_when_run.append(round(t / 0.01) in acks))
    assert acked_when_run == [False, False, False]  # no step's own tick was acked before it ran
    assert acks[:4] == [0, 1, 2, 3]  # and each was acked once its step was done


def test_a_sim_clock_waits_out_a_paused_dcm_and_says_so(caplog):
    """No tick for longer than the timeout (a DCM paused, restarting): the clock says so once
    and goes on waiting; the next tick lets the service step on (before, the service ended)."""
    import threading
    import time
    clock = SimClock(lambda c: None, timeout=0.05)
    clock.on_tick(0, 0.0)
    threading.Timer(0.3, lambda: clock.on_tick(1, 0.02)).start()
    t0 = time.monotonic()
    with caplog.at_level("WARNING", logger="zenoqi.clock"):
        clock.sleep_until(0.02)
    assert time.monotonic() - t0 >= 0.25 and clock.now() == pytest.approx(0.02)
    stalls = [r for r in caplog.records if "is the DCM paused?" in r.getMessage()]
    assert len(stalls) == 1  # once per stall, not once per timeout


def test_a_sim_clock_that_follows_a_new_clock_starts_the_schedule_again():
    """A DCM restarted on its own zero: once its frames are believed the clock follows them,
    the wait for the old clock's deadline ends and the schedule starts again from the new
    time (before, the cycle waited for t = 100 s for good while the new frames came)."""
    import threading
    acks: list[int] = []
    clock = SimClock(acks.append, timeout=1.0)
    sched = Scheduler(0.02, clock)
    ran: list[float] = []
    th = threading.Thread(target=sched.run, args=(lambda k, t: ran.append(round(t, 3)),), kwargs={"max_cycles": 4})
    th.start()
    clock.on_tick(5000, 100.0)
    for _ in range(200):
        if ran:
            break
        threading.Event().wait(0.005)
    clock.on_tick(5001, 100.01)
    assert ran == [100.0]
    for n in range(3):  # the old clock's later ticks: stale, not taken
        clock.on_tick(n, n * 0.01)
    threading.Event().wait(0.05)
    assert ran == [100.0]
    clock.follow(3, 0.03)
    for n in range(4, 12):
        for _ in range(100):  # tick n + 1 once tick n - 1 is acked, as the DCM does
            if acks[-1] == n - 1 or len(ran) == 4:
                break
            threading.Event().wait(0.005)
        clock.on_tick(n, n * 0.01)
    th.join(2)
    assert ran == [100.0, 0.03, 0.05, 0.07] and sched.stats.restarts == 1
    assert 3 in acks  # the followed tick was acknowledged: the DCM is not left waiting for it


def test_a_cycle_that_stops_while_frames_arrive_is_said_and_its_clock_follows_the_frames(caplog):
    """The shell's watch on its own cycle (under the sim clock, in DCM time): believed frames a
    second past the last cycle make it say so once and follow them, which ends the cycle's
    wait; the next cycle says it runs again."""
    from zenoqi.services.runtime.config import ServiceConfig, StackConfig
    from zenoqi.services.runtime.shell import Service, Shell
    shell = Shell(Service(ServiceConfig(period_ms=20), StackConfig(clock="sim")))
    shell.clock = clock = SimClock(lambda c: None, timeout=1.0)
    shell.scheduler = Scheduler(0.02, clock)
    clock.on_tick(100, 1.0)
    shell._stepped(1.0)
    with caplog.at_level("INFO", logger="zenoqi"):
        for c in range(101, 200):  # 0.99 s of frames with no cycle: not yet
            shell._watch_cycle(c, c * 0.01)
        assert not shell._stall_said and clock.now() == pytest.approx(1.0)
        for c in range(200, 260):
            shell._watch_cycle(c, c * 0.01)
        assert shell._stall_said and clock.now() == pytest.approx(2.0)  # followed at the stall, once
        shell._stepped(2.6)
    said = [r.getMessage() for r in caplog.records]
    assert sum("cycle stalled: no cycle for 1.0 s while sensor frames arrive" in m for m in said) == 1
    assert any("the cycle runs again" in m for m in said) and not shell._stall_said


def test_a_burst_of_frames_wakes_the_schedule_early_and_its_cycles_go_on_counting():
    """A DCM paced by LoLA's frames wakes on each frame: after a stall the robot's buffered
    frames come at once, each sleep ends early, and that is not a clock gone back (the DCM's
    cycle numbers restarted from 0 mid-run, and every service refused its frames)."""

    class BurstClock(FakeClock):
        def __init__(self) -> None:
            super().__init__()
            self.buffered = 0

        def sleep_until(self, t: float) -> None:
            self.sleeps.append(t)
            if self.buffered:  # a frame is there already: the wait ends now
                self.buffered -= 1
            elif t > self.t:
                self.t = t

    clock = BurstClock()
    sched = Scheduler(0.012, clock, perf=clock.now)
    cycles: list[int] = []

    def step(k, t):
        cycles.append(k)
        clock.advance(0.001)
        if k == 3:
            clock.advance(0.05)  # a stall: four frames wait in the socket
            clock.buffered = 4

    sched.run(step, max_cycles=12)
    assert cycles == sorted(set(cycles)) and sched.stats.restarts == 0, cycles
