# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #28 Sphere 3 Finger on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 28, name: Sphere 3 Finger, category: power, opposition: pad, virtual_fingers: "2-3", thumb: abducted}
object: prim_sphere_40
hand_pose:            # the palm frame in the object frame
  position_mm: [-86.56, -11.88, -130.41]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 8.15, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -10.84, index_mcp: 51.43, index_pip: 0.0, middle_abd: -7.87, middle_mcp: 51.57, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 33.15, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -12.83, index_mcp: 76.43, index_pip: 10.7, middle_abd: -7.87, middle_mcp: 76.57, middle_pip: 5.28, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 58.15, thumb_mcp: 25.0, thumb_ip: 25.0, index_mcp: 101.43, index_pip: 35.7, middle_mcp: 101.57, middle_pip: 30.28, index_abd: -12.83}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal], min: 2, min_digits: 2}
notes: >-
  Feix #28 Sphere 3 Finger: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python-fcl): pads {'thumb': 0.01, 'index': 1.22, 'middle': 2.58} mm from the object's
  surface (target 1), pad normals {'thumb': 14.3, 'index': 43.7, 'middle': 14.0} deg off the
  direction to it, worst penetration 0 mm, opposition gap 0.106, the other fingers open;
  pregrasp opened 25 deg, approach offset [-40, 0, 0] mm (least sweep clearance 4.4 mm),
  squeeze 12 deg past the grasp. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0,
  hand dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 7 screened rollouts): squeeze 25 deg,
  offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg; full-protocol result PASS.
  Pregrasp cleared by `dexgrasp plan pregrasp` (clearance 0.5 mm; the first keyframe put
  index_distal-middle_distal, index_middle-middle_middle into each other, deepest 0.47 mm):
  index_abd -12.83 -> -10.84 deg.
