"""``python -m zenoqi.services.dcm``: run the DCM."""
import sys

from ..runtime.shell import main_for
from .service import DCM


def main(argv: list[str] | None = None) -> int:
    return main_for(DCM, argv)


if __name__ == "__main__":
    sys.exit(main())
