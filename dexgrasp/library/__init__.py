"""The grasp library: Feix-taxonomy postures of the DexLink hand on the objects of ``objects/``.

:mod:`~dexgrasp.library.feix` holds the taxonomy table, :mod:`~dexgrasp.library.posture` the
posture file format, its validation and loading, :mod:`~dexgrasp.library.jsonschema` the JSON
Schema export. The files live in ``grasp_library/feix/NN_snake_name.yaml``.
"""

from dexgrasp.library.feix import FEIX_TABLE, FeixGrasp, feix_grasp
from dexgrasp.library.jsonschema import posture_json_schema, write_posture_schema
from dexgrasp.library.posture import (
    STAGES,
    ContactGroup,
    LibraryError,
    Posture,
    PostureKeyframe,
    find_posture,
    library_dir,
    load_library,
    load_posture,
    validate_paths,
)

__all__ = ["FEIX_TABLE", "FeixGrasp", "feix_grasp", "STAGES", "Posture", "PostureKeyframe",
           "ContactGroup", "LibraryError", "load_posture", "load_library", "find_posture",
           "validate_paths", "library_dir", "posture_json_schema", "write_posture_schema"]
