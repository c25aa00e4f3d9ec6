"""``python -m services.bench WHAT``."""
import sys

from . import main

sys.exit(main())
