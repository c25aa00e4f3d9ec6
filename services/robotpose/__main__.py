"""``python -m zenoqi.services.robotpose``: run ALRobotPose."""
import sys

from ..runtime.shell import main_for
from .service import ALRobotPose


def main(argv: list[str] | None = None) -> int:
    return main_for(ALRobotPose, argv)


if __name__ == "__main__":
    sys.exit(main())
