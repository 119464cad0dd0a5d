"""The GRASP taxonomy of Feix et al. (2016): 33 human grasp types and their attributes.

Feix, Romero, Schmiedmayer, Dollar, Kragic, "The GRASP Taxonomy of Human Grasp Types", IEEE
Trans. Human-Machine Systems 46(1):66-77, 2016 (Fig. 4, the taxonomy matrix). Each type has a
category (power / intermediate / precision), an opposition type (palm / pad / side), a
virtual-finger assignment and a thumb position (abducted / adducted).

Virtual fingers (VF) use digit numbers: 1 thumb, 2 index, 3 middle, 4 ring, 5 little; "palm"
is the palm. ``virtual_fingers`` is the taxonomy's VF2 entry (the digits that oppose VF1);
``vf1`` is the palm for palm opposition and the thumb for pad and side opposition; ``vf3``
(a digit that counteracts a task force or torque) is given for three types only; parentheses
mark an optional VF. ``note`` says where an entry could not be verified against two public
copies of the table (see grasp_library/README.md).
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass
from pathlib import Path

from dexgrasp.errors import UnknownNameError
from dexgrasp.hand.names import LINK_NAMES

__all__ = ["CATEGORIES", "OPPOSITIONS", "THUMB_POSITIONS", "FeixGrasp", "FEIX_TABLE",
           "feix_grasp", "slugify", "vf_digits", "vf_links", "hint", "check_feix_block",
           "check_contact_groups"]

#: ``NN_snake_name.yaml`` (grasp_library/feix) or ``NN_snake_name__object.yaml`` (a grasp type
#: on another object, e.g. grasp_library/daily/01_large_diameter__soda_can.yaml)
_FILE_RE = re.compile(r"^(\d{2})_([a-z0-9]+(?:_[a-z0-9]+)*)(?:__([a-z0-9_]+))?\.yaml$")

CATEGORIES: tuple[str, ...] = ("power", "intermediate", "precision")
OPPOSITIONS: tuple[str, ...] = ("palm", "pad", "side")
THUMB_POSITIONS: tuple[str, ...] = ("abducted", "adducted")

def slugify(name: str) -> str:
    """``'Sphere 4 Finger'`` -> ``'sphere_4_finger'`` (lower case, runs of other characters
    replaced by one underscore)."""
    return re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_")


def vf_digits(vf: str | None) -> frozenset[str]:
    """Members of a VF entry: ``'2-5'`` -> {'2','3','4','5'}; ``'(1)'`` -> {'1'};
    ``'palm'`` -> {'palm'}; ``None`` -> empty."""
    if not vf:
        return frozenset()
    text = vf.strip("() ")
    if text == "palm":
        return frozenset({"palm"})
    lo, _, hi = text.partition("-")
    return frozenset(str(d) for d in range(int(lo), int(hi or lo) + 1))


@dataclass(frozen=True)
class FeixGrasp:
    """One grasp type of the taxonomy (see the module docstring for the VF notation)."""

    id: int
    name: str
    category: str
    opposition: str
    virtual_fingers: str
    thumb: str
    vf3: str | None = None
    note: str = ""
    vf1: str = ""
    #: the virtual finger whose fingers the grasp keeps straight (its contact group must say
    #: ``extended: true``), or ``None``: #17's index (VF3) along the tool, #22's fingers (VF2)
    #: flat on the object
    extended_vf: int | None = None

    def __post_init__(self):
        # VF1 defaults to the palm for palm opposition and to the thumb for pad and side
        if not self.vf1:
            object.__setattr__(self, "vf1", "palm" if self.opposition == "palm" else "1")

    @property
    def slug(self) -> str:
        return slugify(self.name)

    @property
    def file_stem(self) -> str:
        """The posture file's name without ``.yaml``: ``'01_large_diameter'``."""
        return f"{self.id:02d}_{self.slug}"

    def vf(self, n: int) -> str | None:
        """The entry of VF ``n`` (1, 2 or 3), or ``None`` when the taxonomy gives none."""
        return {1: self.vf1, 2: self.virtual_fingers, 3: self.vf3}.get(n)

    def to_dict(self) -> dict:
        return {"id": self.id, "name": self.name, "category": self.category,
                "opposition": self.opposition, "virtual_fingers": self.virtual_fingers,
                "thumb": self.thumb, "vf1": self.vf1, "vf3": self.vf3,
                "extended_vf": self.extended_vf, "note": self.note}


_ONE_SOURCE = "only one public copy of the table checked gives this entry"
_CONSISTENT = "cell given by one copy; the other omits this type and is only consistent with it"
_T = FeixGrasp
#: The 33 grasp types in taxonomy order.
FEIX_TABLE: tuple[FeixGrasp, ...] = (
    _T(1, "Large Diameter", "power", "palm", "2-5", "abducted"),
    _T(2, "Small Diameter", "power", "palm", "2-5", "abducted"),
    _T(3, "Medium Wrap", "power", "palm", "2-5", "abducted"),
    _T(4, "Adducted Thumb", "power", "palm", "2-5", "adducted", vf3="1",
       note="VF3 '1': " + _ONE_SOURCE),
    _T(5, "Light Tool", "power", "palm", "2-5", "adducted", vf3="(1)",
       note="VF3 '(1)': " + _ONE_SOURCE),
    _T(6, "Prismatic 4 Finger", "precision", "pad", "2-5", "abducted",
       note="cell (precision, pad, 2-5, abducted): " + _ONE_SOURCE),
    _T(7, "Prismatic 3 Finger", "precision", "pad", "2-4", "abducted"),
    _T(8, "Prismatic 2 Finger", "precision", "pad", "2-3", "abducted"),
    _T(9, "Palmar Pinch", "precision", "pad", "2", "abducted"),
    _T(10, "Power Disk", "power", "palm", "2-5", "abducted"),
    _T(11, "Power Sphere", "power", "palm", "2-5", "abducted"),
    _T(12, "Precision Disk", "precision", "pad", "2-5", "abducted"),
    _T(13, "Precision Sphere", "precision", "pad", "2-5", "abducted"),
    _T(14, "Tripod", "precision", "pad", "2-3", "abducted"),
    _T(15, "Fixed Hook", "power", "palm", "2-5", "adducted", note=_CONSISTENT),
    _T(16, "Lateral", "intermediate", "side", "2", "adducted"),
    _T(17, "Index Finger Extension", "power", "palm", "3-5", "adducted", vf3="2",
       note="VF3 '2': " + _ONE_SOURCE, extended_vf=3),
    _T(18, "Extension Type", "power", "pad", "2-4", "abducted",
       note="VF2 '2-4' per the taxonomy-cell copy; the other copy gives '2-5'"),
    _T(19, "Distal Type", "power", "pad", "2-5", "abducted"),
    _T(20, "Writing Tripod", "precision", "side", "3", "abducted",
       note="VF2 '3' per the taxonomy-cell copy; the other copy gives '2'"),
    _T(21, "Tripod Variation", "intermediate", "side", "3-4", "abducted",
       note="whole entry: " + _ONE_SOURCE),
    _T(22, "Parallel Extension", "precision", "pad", "2-5", "adducted", extended_vf=2),
    _T(23, "Adduction Grip", "intermediate", "side", "2", "abducted", vf1="3",
       note="VF1 (middle finger) is inferred from the grasp, not given by the copies checked; "
            "one copy lists the category as power"),
    _T(24, "Tip Pinch", "precision", "pad", "2", "abducted"),
    _T(25, "Lateral Tripod", "intermediate", "side", "3", "abducted",
       note="thumb 'abducted' per the taxonomy-cell copy; the other copy gives 'adducted'"),
    _T(26, "Sphere 4 Finger", "power", "pad", "2-4", "abducted"),
    _T(27, "Quadpod", "precision", "pad", "2-4", "abducted"),
    _T(28, "Sphere 3 Finger", "power", "pad", "2-3", "abducted"),
    _T(29, "Stick", "intermediate", "side", "2", "adducted"),
    _T(30, "Palmar", "power", "palm", "2-5", "adducted"),
    _T(31, "Ring", "power", "pad", "2", "abducted"),
    _T(32, "Ventral", "intermediate", "side", "2", "adducted", note=_CONSISTENT),
    _T(33, "Inferior Pincer", "precision", "pad", "2", "abducted"),
)

#: grasp types with an extended finger, by Feix id: the virtual finger whose contact group
#: must say ``extended: true`` (:attr:`FeixGrasp.extended_vf`)
EXTENDED_VF = {g.id: g.extended_vf for g in FEIX_TABLE if g.extended_vf}
_BY_ID = {g.id: g for g in FEIX_TABLE}
_BY_KEY = {k: g for g in FEIX_TABLE for k in (g.slug, g.file_stem, g.name.lower())}


def feix_grasp(key: int | str) -> FeixGrasp:
    """A grasp type by id (``1``, ``'1'``, ``'01'``), name (``'Large Diameter'``), slug
    (``'large_diameter'``) or file stem (``'01_large_diameter'``)."""
    if isinstance(key, int) and not isinstance(key, bool) and key in _BY_ID:
        return _BY_ID[key]
    text = str(key).strip()
    if text.isdigit() and int(text) in _BY_ID:
        return _BY_ID[int(text)]
    hit = _BY_KEY.get(text.lower()) or _BY_KEY.get(slugify(text))
    if hit is None:
        raise UnknownNameError("Feix grasp", text, [g.file_stem for g in FEIX_TABLE])
    return hit


def vf_links(grasp: FeixGrasp, vf: int) -> tuple[str, ...]:
    """Links that may be listed for virtual finger ``vf`` of ``grasp``: the links of its
    digits (the palm for 'palm'); in palm opposition the thumb may also be listed with VF1."""
    members = set(vf_digits(grasp.vf(vf)))
    if vf == 1 and grasp.opposition == "palm":
        members.add("1")
    digit = {"palm": "palm", "thumb": "1", "index": "2", "middle": "3", "ring": "4",
             "little": "5"}
    return tuple(n for n in LINK_NAMES if digit[n.split("_")[0]] in members)


def hint(name: str, valid) -> str:
    """`` (did you mean a, b?)`` for close matches of ``name`` in ``valid``, else ``''``."""
    close = difflib.get_close_matches(name, list(valid), n=3)
    return f" (did you mean {', '.join(close)}?)" if close else ""


def check_feix_block(file: str, feix, ok) -> tuple[list[tuple[tuple, str]], FeixGrasp | None]:
    """Problems ``(path, message)`` of a posture file's ``feix`` block against its file name
    ``NN_snake_name.yaml`` and the table, and the grasp it names (``None`` if unknown).
    ``ok(path)`` says whether ``path`` passed the schema (only those are compared)."""
    out: list[tuple[tuple, str]] = []
    name = Path(file).name
    m = _FILE_RE.match(name)
    grasp = None
    if not m:
        out.append((("feix",), f"file name '{name}' is not NN_snake_name.yaml or "
                               f"NN_snake_name__object.yaml (e.g. 01_large_diameter.yaml)"))
    elif not 1 <= int(m[1]) <= len(FEIX_TABLE):
        out.append((("feix",), f"file name '{name}': no Feix grasp number {m[1]} (01..33)"))
    else:
        grasp = feix_grasp(int(m[1]))
    if not isinstance(feix, dict):
        return out, grasp
    from_file = grasp
    if "id" in feix and ok(("feix", "id")):
        if grasp is not None and feix["id"] != grasp.id:
            out.append((("feix", "id"), f"id {feix['id']} does not match the file name "
                                        f"'{name}' (Feix #{grasp.id})"))
        grasp = feix_grasp(feix["id"])
    if grasp is None:
        return out, None
    if m and grasp is from_file and m[2] != grasp.slug:
        out.append((("feix", "name"), f"file name '{name}' does not match Feix #{grasp.id} "
                                      f"'{grasp.name}'; expected {grasp.file_stem}.yaml"))
    for key in ("name", "category", "opposition", "virtual_fingers", "thumb"):
        want = getattr(grasp, key)
        if key in feix and ok(("feix", key)) and feix[key] != want:
            out.append((("feix", key), f"must be {want!r} for Feix #{grasp.id} {grasp.name} "
                                       f"(taxonomy table), got {feix[key]!r}"))
    if grasp.vf3 and "vf3" not in feix:
        out.append((("feix",), f"missing field vf3: Feix #{grasp.id} has VF3 {grasp.vf3!r}"))
    elif "vf3" in feix and ok(("feix", "vf3")) and feix["vf3"] != grasp.vf3:
        msg = f"must be {grasp.vf3!r}" if grasp.vf3 else "must be absent: the taxonomy gives " \
                                                         "no VF3"
        out.append((("feix", "vf3"), f"{msg} for Feix #{grasp.id} {grasp.name}, got "
                                     f"{feix['vf3']!r}"))
    return out, grasp


def check_contact_groups(groups, grasp: FeixGrasp | None, ok) -> list[tuple[tuple, str]]:
    """Problems of ``expected_contacts``: unknown or repeated links, links outside their
    virtual finger, ``min`` above the number of links, a VF the grasp lacks, no VF2 group."""
    out: list[tuple[tuple, str]] = []
    vfs = set()
    for i, g in enumerate(groups if isinstance(groups, list) else []):
        if not isinstance(g, dict):
            continue
        p = ("expected_contacts", i)
        vf = g.get("vf") if ok(p + ("vf",)) else None
        vfs.add(vf)
        allowed = None
        if grasp is not None and vf is not None:
            if grasp.vf(vf) is None:
                out.append((p + ("vf",), f"Feix #{grasp.id} {grasp.name} has no VF{vf}"))
            else:
                allowed = vf_links(grasp, vf)
        links = g.get("links")
        if not isinstance(links, list):
            continue
        seen: set[str] = set()
        for j, link in enumerate(links):
            if not isinstance(link, str):
                continue
            if link not in LINK_NAMES:
                out.append((p + ("links", j), f"unknown link '{link}'{hint(link, LINK_NAMES)}"
                                              f"; valid: {', '.join(LINK_NAMES)}"))
            elif link in seen:
                out.append((p + ("links", j), f"link '{link}' is listed twice"))
            elif allowed is not None and link not in allowed:
                out.append((p + ("links", j), f"link '{link}' is not part of VF{vf} "
                            f"({grasp.vf(vf)}) of Feix #{grasp.id} {grasp.name}"))
            seen.add(link)
        n_min = g.get("min", 1)
        if ok(p + ("min",)) and ok(p + ("links",)) and n_min > len(set(links)):
            out.append((p + ("min",), f"min {n_min} exceeds the number of links "
                                      f"({len(set(links))})"))
        if g.get("region") == "tip" and ok(p + ("links",)):
            for j, link in enumerate(links):
                if isinstance(link, str) and link in LINK_NAMES and \
                        not link.endswith("_distal"):
                    out.append((p + ("links", j), f"link '{link}' has no fingertip: a "
                                                  f"region 'tip' group lists distal links "
                                                  f"only"))
        if grasp is not None and vf == grasp.extended_vf and g.get("extended") is not True \
                and ok(p):
            out.append((p, f"Feix #{grasp.id} {grasp.name}'s VF{vf} is an extended finger: "
                           f"the group needs 'extended: true'"))
        if g.get("extended") is True and ok(p + ("links",)):
            for j, link in enumerate(links):
                if isinstance(link, str) and link.split("_")[0] in ("thumb", "palm"):
                    out.append((p + ("links", j), f"link '{link}' is not a finger's: an "
                                                  f"'extended' group lists the links of "
                                                  f"fingers with a PIP joint only"))
        n_dig = g.get("min_digits", 1)
        digits = {str(ln).split("_")[0] for ln in links}
        if ok(p + ("min_digits",)) and ok(p + ("links",)) and n_dig > len(digits):
            out.append((p + ("min_digits",), f"min_digits {n_dig} exceeds the number of "
                                             f"digits of the links ({len(digits)})"))
    if grasp is not None and isinstance(groups, list) and ok(("expected_contacts",)) and \
            2 not in vfs:
        out.append((("expected_contacts",), f"needs a group for VF2 ({grasp.virtual_fingers}) "
                                            f"of Feix #{grasp.id} {grasp.name}"))
    return out
