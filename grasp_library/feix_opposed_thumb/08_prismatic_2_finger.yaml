# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #8 Prismatic 2 Finger on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 8, name: Prismatic 2 Finger, category: precision, opposition: pad, virtual_fingers: "2-3", thumb: abducted}
object: prim_cylinder_prismatic
hand_pose:            # the palm frame in the object frame
  position_mm: [-88.84, -117.76, 15.33]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 59.74, thumb_cmc: 10.05, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -2.13, index_mcp: 94.56, index_pip: 0.0, middle_abd: 1.81, middle_mcp: 93.69, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 59.74, thumb_cmc: 35.05, thumb_mcp: 0.48, thumb_ip: 1.16, index_abd: -2.13, index_mcp: 120.0, index_pip: 18.71, middle_abd: 6.07, middle_mcp: 118.69, middle_pip: 3.3, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 59.74, thumb_cmc: 47.05, thumb_mcp: 12.48, thumb_ip: 13.16, index_abd: -2.13, index_mcp: 120.0, index_pip: 30.71, middle_abd: 6.07, middle_mcp: 120.0, middle_pip: 15.3, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal], min: 2, min_digits: 2}
notes: >-
  Feix #8 Prismatic 2 Finger: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python-fcl): pads {'thumb': 1.0, 'index': 1.0, 'middle': 1.01} mm from the object's surface
  (target 1), pad normals {'thumb': 24.7, 'index': 7.5, 'middle': 15.7} deg off the direction
  to it, worst penetration 0 mm, opposition gap 0.002, the other fingers open; pregrasp opened
  25 deg, approach offset [-40.0, 0.0, 0.0] mm (least sweep clearance 3.5 mm), squeeze 12 deg
  past the grasp. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, hand
  dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 5 screened rollouts): squeeze file deg,
  offset (-1.0, -1.3, 5.8) mm, finger abduction x1, thumb_abd +0 deg, index closed +16 deg
  further; full-protocol result PASS. Re-planned on 2026-12-18: `plan pad --spec` run on this
  file as it stood after the 2026-12-17 tune (planned gap 0.215; it lost the prism under the
  +x disturbance), the opposition refinement taking the gap from 0.129 to 0.002, then `plan
  tune --spec --budget 10`. Pregrasp cleared by `dexgrasp plan pregrasp` (clearance 0.5 mm;
  the first keyframe put index_distal-middle_distal, index_middle-middle_middle into each
  other, deepest 1.13 mm): middle_abd 6.07 -> 1.81 deg.
