# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #17 Index Finger Extension on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# derived from this library's #5 Light Tool (index extended);
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 17, name: Index Finger Extension, category: power, opposition: palm, virtual_fingers: "3-5", thumb: adducted, vf3: "2"}
object: prim_tool_handle
hand_pose:            # the palm frame in the object frame
  position_mm: [-31.65, -91.19, -15.62]
  rpy_deg: [-80.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 6.25, thumb_abd: -60.0, thumb_cmc: 72.39, thumb_mcp: 0.0, thumb_ip: 46.36}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 110.25, index_pip: 0, middle_mcp: 90.48, middle_pip: 89.02, ring_mcp: 53.04, ring_pip: 87.92, little_mcp: 30.54, little_pip: 81.33, thumb_abd: -60.0, thumb_cmc: 38.8, thumb_mcp: 65.12, thumb_ip: 24.94}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 120.0, index_pip: 0, middle_mcp: 100.48, middle_pip: 89.02, ring_mcp: 63.04, ring_pip: 89.02, little_mcp: 40.54, little_pip: 89.02, thumb_abd: -60.0, thumb_cmc: 28.8, thumb_mcp: 75.12, thumb_ip: 14.94}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 3, min_digits: 3}
  - {vf: 3, links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1, extended: true}
notes: >-
  Index finger extension: the 25 mm handle held by middle, ring and little (VF2) against the
  thumb's proximal phalanx (VF1; the palm does not touch it), the index out of the wrap and
  extended (PIP crank at 0, so PIP and DIP straight), resting on the handle with its proximal
  phalanx (VF3). Re-made on 2026-12-18 from this library's #5 Light Tool (tuned for this hand;
  it holds the same handle in all six directions but misses the palm): the same hand pose and
  keyframes with the index's PIP crank held at 0 and its MCP driven to 100 deg (grasp) and 110
  deg (squeeze). The port of the built-in first guess lost the handle at release. The handle
  crosses the extended index at about 84 deg instead of lying along it as in Feix's picture: the
  hand pose turned 15 or 30 deg about the palm normal towards the hypothenar diagonal (as the
  built-in #17 is) lost the index's contact or the handle in `plan tune --spec --budget 8`.
  `dexgrasp library check --spec` (protocol dexgrasp): PASS, drift 0.18 mm, rotation 1.2 deg,
  epsilon 0.30; the index presses with 0.28 N, the weakest expected contact. Tuned by `dexgrasp
  plan tune` (protocol dexgrasp, seed 0, hand dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 6
  screened rollouts): squeeze file deg, offset (0.0, 0.0, 0.0) mm, finger abduction x1,
  thumb_abd +0 deg, squeeze 10 deg past where thumb_cmc, thumb_mcp, thumb_ip, index_mcp,
  middle_mcp, ring_mcp, ring_pip, little_mcp, little_pip stalled; full-protocol result PASS; 1
  of 2 repeats with the palm shifted by N(0, 0.5 mm) per axis pass (2026-12-20, AMD EPYC; the
  file before it failed here: the index off the handle, -x turned it 15.7 deg). Re-tuned for the
  hand's true contact geometry (2026-12-21): `dexgrasp plan tune --protocol exact --spec ...
  --budget 6` (squeeze 10 deg past where thumb_cmc, index_mcp, middle_mcp, ring_mcp, little_mcp
  and little_pip stalled in the file before), which lost the index under `exact`; `library check
  --spec`: PASS under `dexgrasp` (drift 0.4 mm, rotation 1.9 deg, weakest contact 1.1 N) and
  `exact` (1.1 mm, 12.1 deg, 2.85 N).
