# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #14 Tripod on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 14, name: Tripod, category: precision, opposition: pad, virtual_fingers: "2-3", thumb: abducted}
object: prim_sphere_30
hand_pose:            # the palm frame in the object frame
  position_mm: [-85.19, -13.45, -118.36]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 41.08, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -47.47, index_mcp: 89.11, index_pip: 0.0, middle_abd: -36.73, middle_mcp: 66.2, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 41.08, thumb_cmc: 24.95, thumb_mcp: 2.84, thumb_ip: 2.86, index_abd: -47.47, index_mcp: 97.03, index_pip: 10.51, middle_abd: -36.73, middle_mcp: 68.5, middle_pip: 34.49, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 24.95, thumb_mcp: 2.84, thumb_ip: 2.86, index_mcp: 107.03, index_pip: 20.51, middle_mcp: 78.5, middle_pip: 44.49}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal], min: 2, min_digits: 2}
notes: >-
  Feix #14 Tripod: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic, python-fcl):
  pads {'thumb': 1.0, 'index': 1.02, 'middle': 1.09} mm from the object's surface (target 1),
  pad normals {'thumb': 17.2, 'index': 29.7, 'middle': 43.2} deg off the direction to it,
  worst penetration 0.18 mm, opposition gap 0.183, the other fingers open; pregrasp opened 25
  deg, approach offset [-40.0, 0.0, 0.0] mm (least sweep clearance 2.1 mm), squeeze 12 deg
  past the grasp. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, hand
  dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 2 screened rollouts): squeeze file deg,
  offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg, squeeze 10 deg past where
  index_mcp, index_pip, middle_mcp, middle_pip stalled; full-protocol result PASS (2026-12-20,
  AMD EPYC; the file before it failed here, flung by the -y and -z pushes). Not robust: with
  `--robust 2` (seed 0) the same candidate passed 0 of 2 repeats with the palm shifted by N(0,
  0.5 mm) per axis.
