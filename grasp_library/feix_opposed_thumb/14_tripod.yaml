# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #14 Tripod on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 14, name: Tripod, category: precision, opposition: pad, virtual_fingers: "2-3", thumb: abducted}
object: prim_sphere_30
hand_pose:            # the palm frame in the object frame
  position_mm: [-85.09, -15.2, -122.89]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 8.68, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -0.88, index_mcp: 68.47, index_pip: 0.0, middle_abd: 2.73, middle_mcp: 77.22, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 29.24, thumb_mcp: 7.89, thumb_ip: 0.0, index_abd: -2.91, index_mcp: 76.48, index_pip: 17.25, middle_abd: 2.73, middle_mcp: 87.38, middle_pip: 6.91, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 34.24, thumb_mcp: 12.89, thumb_ip: 5.0, index_abd: -2.91, index_mcp: 81.48, index_pip: 22.25, middle_abd: 2.73, middle_mcp: 92.38, middle_pip: 11.91, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal], min: 2, min_digits: 2}
notes: >-
  Feix #14 Tripod: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic, python-fcl):
  pads {'thumb': 1.07, 'index': 1.16, 'middle': 1.21} mm from the object's surface (target 1),
  pad normals {'thumb': 14.0, 'index': 46.1, 'middle': 24.3} deg off the direction to it,
  worst penetration 0.26 mm, opposition gap 0.232, the other fingers open; pregrasp opened 25
  deg, approach offset [-40.0, 0.0, 0.0] mm (least sweep clearance 2.3 mm), squeeze 12 deg
  past the grasp. Pregrasp cleared by `dexgrasp plan pregrasp` (clearance 0.5 mm; the first
  keyframe put index_distal-middle_distal, index_middle-middle_middle into each other, deepest
  0.33 mm): index_abd -2.91 -> -0.88 deg. Tuned by `dexgrasp plan tune` (protocol dexgrasp,
  seed 0, hand dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 6 screened rollouts): squeeze
  file deg, offset (-1.2, 0.8, 2.6) mm, finger abduction x1, thumb_abd +0 deg, squeeze 5 deg
  past where thumb_cmc, thumb_mcp, thumb_ip, index_mcp, index_pip, middle_mcp, middle_pip
  stalled; full-protocol result PASS.
