# DCM: the 10 ms device bridge.
period_ms: 10
realtime: {policy: fifo, priority: 80, lock_memory: true}   # wall clock only; highest: the device bridge (docs/DEPLOYMENT.md)
backend: mujoco          # mujoco (simulated NAO) | mock | replay (MCAP log) | lola (NAO V6): docs/BACKENDS.md
backend_params:
  posture: Crouch        # where the simulated robot starts, at rest (a NAO at rest crouches)
  stiffness: 1.0         # stiffness after start-up (a NAO boots limp; its limp crouch holds too)
  seed: 0
  encoder_noise: 0.0     # rad, standard deviation
ack_timeout_s: 5.0
wait_participants_s: 60
publish_truth: false
record: null
fault_injection: true    # injectFault (pushes, placements, faults): the simulator's; false (the default) on a real NAO             # a path: record every frame and command to this MCAP file
