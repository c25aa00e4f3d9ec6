# The stack in containers (docker/compose.yaml, generated from this file by `zenoqi compose`):
# each service in its own container, all meeting at the Zenoh router container. Clients on
# other machines connect to the router's published port: zenoqi --connect tcp/<docker host>:7447
namespace: nao
clock: wall
router: tcp/router:7447
services:
  ALMemory: {module: zenoqi.services.almemory, config: almemory.yaml}
  DCM: {module: zenoqi.services.dcm, config: dcm.yaml}
  ALRobotPose: {module: zenoqi.services.robotpose, config: robotpose.yaml}
  ALMotion: {module: zenoqi.services.motion, config: motion.yaml}
