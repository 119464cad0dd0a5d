"""The hand description file: provenance of every number, validation with file:line errors."""

from __future__ import annotations

import re

import pytest

from dexgrasp.errors import SpecError
from dexgrasp.hand.spec import DEFAULT_SPEC_PATH, HandSpec
from dexgrasp.yamlio import load_yaml

TEXT = DEFAULT_SPEC_PATH.read_text()


def _numbers(node, path=()):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _numbers(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _numbers(v, path + (i,))
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        yield path


def _covered(data, path) -> bool:
    """A number is covered by an ancestor's ``source``, or by a ``sources`` entry naming it."""
    for depth in range(len(path) - 1, -1, -1):
        block = data
        for p in path[:depth]:
            block = block[p]
        if not isinstance(block, dict):
            continue
        if "source" in block:
            return True
        if "sources" in block and str(path[depth]) in block["sources"]:
            return True
        if "sources" in block and path[0] == "actuators":
            return True  # one sources block documents every actuator row's limits and signs
    return False


def test_every_number_says_where_it_comes_from():
    data = load_yaml(DEFAULT_SPEC_PATH).data
    missing = [".".join(map(str, p)) for p in _numbers(data)
               if p != ("version",) and not _covered(data, p)]
    assert not missing, f"numbers without a source: {missing}"


def test_default_spec_loads_in_si():
    spec = HandSpec.default()
    assert spec.finger.width == pytest.approx(0.017)
    assert len(spec.actuators) == 16
    assert spec.cost_total_usd == pytest.approx(390.0)  # Table II total, summed from the rows
    assert spec.paper_cost_usd == 390.0


def _write(tmp_path, text):
    p = tmp_path / "hand.yaml"
    p.write_text(text)
    return p


def _line_of(text, needle):
    return next(i + 1 for i, line in enumerate(text.splitlines()) if needle in line)


@pytest.mark.parametrize("old,new,field,msg", [
    ("  width_mm: 17.0\n  thickness_mm: 16.0\n  pad_depth_mm: 7.0",
     "  width_mm: 17.0\n  thickness_mm: 16.0\n  pad_depth_mm: 7.0\n  widht_mm: 3",
     "finger.widht_mm", "unknown field"),
    ("  proximal_mm: 50.4\n", "  proximal_mm: fifty\n", "finger.proximal_mm", "expected a number"),
    ("  proximal_mm: 50.4\n", "  proximal_mm: -50.4\n", "finger.proximal_mm", "must be > 0"),
    ("thumb_ip:   {type: dc_motor_worm, motor: phi6_136, mechanism: worm, min_deg: 0.0, "
     "max_deg: 80.0}", "thumb_ip:   {type: dc_motor_worm, motor: phi6_136, mechanism: worm, "
     "min_deg: 90.0, max_deg: 80.0}", "actuators.thumb_ip.max_deg", "must exceed"),
    ("  index_abd:  {type: servo,", "  index_abdd:  {type: servo,", "actuators.index_abdd",
     "unknown field"),
    ("  branch: -1\n  source: \"[derived] dexgrasp design", "  branch: 2\n  source: \"[derived] "
     "dexgrasp design", "crossed_fourbar.branch", "branch must be 1 or -1"),
])
def test_bad_spec_reports_file_line_field(tmp_path, old, new, field, msg):
    assert old in TEXT, old
    text = TEXT.replace(old, new, 1)
    p = _write(tmp_path, text)
    with pytest.raises(SpecError) as exc:
        HandSpec.load(p)
    s = str(exc.value)
    m = re.match(rf"{re.escape(str(p))}:(\d+): {re.escape(field)}: ", s)
    assert m, s
    assert msg in s
    key = field.split(".")[-1]
    assert int(m.group(1)) == _line_of(text, key if key != "max_deg" else "thumb_ip:")


def test_yaml_syntax_error_has_a_line(tmp_path):
    p = _write(tmp_path, TEXT.replace("palm:\n", "palm: [\n", 1))
    with pytest.raises(SpecError, match=rf"{re.escape(str(p))}:\d+: YAML syntax error"):
        HandSpec.load(p)


def test_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(SpecError, match="cannot read file"):
        HandSpec.load(tmp_path / "nope.yaml")
