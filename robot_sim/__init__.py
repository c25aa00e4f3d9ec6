"""The simulated NAO V6: model, sensors, scenarios, rendering."""
import os

# MuJoCo picks its GL backend at import: offscreen OSMesa unless the caller chose (egl, glfw).
os.environ.setdefault("MUJOCO_GL", "osmesa")
os.environ.setdefault("PYOPENGL_PLATFORM", os.environ["MUJOCO_GL"])
