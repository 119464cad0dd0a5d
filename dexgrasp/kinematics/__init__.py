"""Pure-numpy kinematics of the DexLink hand (no pybullet, no fcl)."""

from dexgrasp.kinematics.crossed_fourbar import CrossedFourBar
from dexgrasp.kinematics.hand import (
    ACTUATOR_NAMES,
    JOINT_NAMES,
    HandKinematics,
    OffManifoldError,
)
from dexgrasp.kinematics.planar_fourbar import PlanarFourBar
from dexgrasp.kinematics.spherical_fourbar import SphericalFourBar

__all__ = ["HandKinematics", "ACTUATOR_NAMES", "JOINT_NAMES", "OffManifoldError",
           "CrossedFourBar", "SphericalFourBar", "PlanarFourBar"]
