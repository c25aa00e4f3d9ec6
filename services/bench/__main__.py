"""``python -m zenoqi.services.bench WHAT``."""
import sys

from . import main

sys.exit(main())
