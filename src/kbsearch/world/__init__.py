"""The simulated world: scenarios, the MuJoCo model built from them (MjSpec), and the robot.

This package is the only code that imports mujoco. Offscreen rendering on
the CPU needs MUJOCO_GL set before that import; it is set here, to EGL
through Mesa unless the user chose otherwise.
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
