"""Grasp objects: the catalog (``objects/catalog.yaml``) and the generator of their meshes/URDFs.

``load_catalog()`` -> ``{name: ObjectSpec}`` (SI units); ``object_urdf(name)`` -> the generated
URDF; ``list_objects(category)``; ``objects_dir()``. ``generate_all`` and ``check_generated``
(trimesh-based) are imported lazily from :mod:`dexgrasp.objects.generate`.
"""

from __future__ import annotations

from dexgrasp.objects.catalog import (
    CATEGORIES,
    FEIX_GRASPS,
    SHAPES,
    SOURCE_KINDS,
    ObjectSpec,
    catalog_path,
    list_objects,
    load_catalog,
    object_urdf,
    objects_dir,
)

__all__ = ["CATEGORIES", "FEIX_GRASPS", "SHAPES", "SOURCE_KINDS", "ObjectSpec", "catalog_path",
           "list_objects", "load_catalog", "object_urdf", "objects_dir", "generate_all",
           "check_generated"]


def __getattr__(name: str):
    if name in ("generate_all", "check_generated"):
        from dexgrasp.objects import generate

        return getattr(generate, name)
    raise AttributeError(f"module 'dexgrasp.objects' has no attribute '{name}'")
