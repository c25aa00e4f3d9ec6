"""DCM service: the 10 ms device bridge."""
from .service import DCM, DCMConfig

__all__ = ["DCM", "DCMConfig"]
