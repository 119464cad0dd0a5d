"""Grasp metrics: analytic grasp quality (Ferrari-Canny epsilon, wrench-space volume)."""

from dexgrasp.metrics.grasp_quality import (
    FORCE_CLOSURE_TOL,
    GraspQuality,
    MergedContacts,
    contacts_from_points,
    ferrari_canny_l1,
    ferrari_canny_linf,
    force_closure,
    grasp_quality,
    gws_volume,
    primitive_wrenches,
)

__all__ = [
    "FORCE_CLOSURE_TOL",
    "GraspQuality",
    "MergedContacts",
    "contacts_from_points",
    "ferrari_canny_l1",
    "ferrari_canny_linf",
    "force_closure",
    "grasp_quality",
    "gws_volume",
    "primitive_wrenches",
]
