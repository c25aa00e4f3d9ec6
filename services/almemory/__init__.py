"""ALMemory service."""
from .service import ALMemory, ALMemoryConfig

__all__ = ["ALMemory", "ALMemoryConfig"]
