"""``python -m zenoqi.services.almemory``: run ALMemory."""
import sys

from ..runtime.shell import main_for
from .service import ALMemory


def main(argv: list[str] | None = None) -> int:
    return main_for(ALMemory, argv)


if __name__ == "__main__":
    sys.exit(main())
