# One robot's stack: what every process shares. Each service listens on its own port and
# connects to the others (a Zenoh peer mesh, no multicast); clients connect to any of them.
namespace: nao
clock: sim            # sim: the DCM steps MuJoCo and services run in lockstep; wall: real time
host: 127.0.0.1
ports:
  ALMemory: 7447
  DCM: 7448
  ALRobotPose: 7449
  ALMotion: 7450
services:
  ALMemory: {module: zenoqi.services.almemory, config: almemory.yaml}
  DCM: {module: zenoqi.services.dcm, config: dcm.yaml}
  ALRobotPose: {module: zenoqi.services.robotpose, config: robotpose.yaml}
  ALMotion: {module: zenoqi.services.motion, config: motion.yaml}
sim_participants: [ALRobotPose, ALMotion]
