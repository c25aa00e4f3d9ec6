"""docker/compose.yaml from a stack file: the same services, commands and config files as
the launcher (``zenoqi up``) would run, one container each, plus the Zenoh router.

``zenoqi compose > docker/compose.yaml`` regenerates it; a test checks that the committed
file is what this module makes of ``configs/stack.compose.yaml``.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from .config import StackConfig, load_model
from .launcher import Supervisor

#: where configs/ is mounted in the containers
MOUNT = "/etc/zenoqi"
IMAGE = "zenoqi:0.1.0"


def container_name(service: str) -> str:
    return service.lower()


def render(stack_path: Path) -> dict[str, Any]:
    stack: StackConfig = load_model(stack_path, StackConfig)
    if not stack.router:
        raise ValueError(f"{stack_path}: a compose stack needs a 'router' endpoint (services in containers meet there)")
    host_dir = stack_path.resolve().parent
    sup = Supervisor(stack_path)

    def inside(argv: list[str]) -> list[str]:
        # the launcher's command with this machine's paths swapped for the container's
        out = ["python", *argv[1:]]
        return [a.replace(str(host_dir), MOUNT) for a in out]

    def container(command: list[str], **extra: Any) -> dict[str, Any]:
        # every service names the build: one cached image, and no pull of an unbuilt tag
        return {"image": IMAGE, "build": {"context": "..", "dockerfile": "docker/Dockerfile"},
                "command": command, "volumes": [f"../configs:{MOUNT}:ro"],
                "environment": {"ZENOQI_CONFIG_DIR": MOUNT, "MUJOCO_GL": "osmesa"},
                "restart": "unless-stopped", **extra}

    port = stack.router.rsplit(":", 1)[-1]
    services: dict[str, Any] = {
        "router": container(["python", "-m", "zenoqi.services.cli", "--stack", f"{MOUNT}/{stack_path.name}", "router"],
                            ports=[f"{port}:{port}"]),
    }
    for name in stack.services:
        # SYS_NICE and IPC_LOCK: the real-time scheduling and locked memory the services ask for
        services[container_name(name)] = container(inside(sup.command(name)), depends_on=["router"],
                                                   cap_add=["SYS_NICE", "IPC_LOCK"])
    return {"name": "zenoqi", "services": services}
