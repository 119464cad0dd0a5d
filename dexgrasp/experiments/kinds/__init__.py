"""The physics experiment kinds; importing this package registers them with the runner."""

from dexgrasp.experiments.kinds import (  # noqa: F401
    fingertip_force,
    grasp_set,
    passive_load,
    payload,
    step_response,
)
