"""``python -m zenoqi.services.motion``: run ALMotion."""
import sys

from ..runtime.shell import main_for
from .service import ALMotion


def main(argv: list[str] | None = None) -> int:
    return main_for(ALMotion, argv)


if __name__ == "__main__":
    sys.exit(main())
