# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #13 Precision Sphere on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 13, name: Precision Sphere, category: precision, opposition: pad, virtual_fingers: "2-5", thumb: abducted}
object: prim_sphere_50
hand_pose:            # the palm frame in the object frame
  position_mm: [-68.05, -4.54, -139.63]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 59.97, thumb_cmc: 16.19, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: 15.14, index_mcp: 25.01, index_pip: 0.0, middle_abd: 20.03, middle_mcp: 7.08, middle_pip: 0.0, ring_abd: -16.46, ring_mcp: 0.0, ring_pip: 0.0, little_abd: -19.7, little_mcp: 20.21, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 59.97, thumb_cmc: 41.19, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: 15.14, index_mcp: 50.01, index_pip: 20.22, middle_abd: 21.86, middle_mcp: 32.08, middle_pip: 16.98, ring_abd: -16.46, ring_mcp: 24.84, ring_pip: 13.45, little_abd: -26.76, little_mcp: 45.21, little_pip: 0.25}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 59.97, thumb_cmc: 53.19, thumb_mcp: 12.0, thumb_ip: 12.0, index_abd: 15.14, index_mcp: 62.01, index_pip: 32.22, middle_abd: 21.86, middle_mcp: 44.08, middle_pip: 28.98, ring_abd: -16.46, ring_mcp: 36.84, ring_pip: 25.45, little_abd: -26.76, little_mcp: 57.21, little_pip: 12.25}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal, ring_distal, little_distal], min: 4, min_digits: 4}
notes: >-
  Feix #13 Precision Sphere: pad grasp planned by `dexgrasp plan pad` (seed 1; kinematic,
  python-fcl): pads {'thumb': 0.72, 'index': 5.02, 'middle': 1.0, 'ring': 2.13, 'little':
  1.55} mm from the object's surface (target 1), pad normals {'thumb': 13.2, 'index': 70.7,
  'middle': 24.4, 'ring': 17.8, 'little': 53.5} deg off the direction to it, worst penetration
  1.45 mm, opposition gap 0.007, the other fingers open; pregrasp opened 25 deg, approach
  offset [-40.0, 0.0, 0.0] mm (least sweep clearance 1.3 mm), squeeze 12 deg past the grasp.
  Pregrasp cleared by `dexgrasp plan pregrasp` (clearance 0.5 mm; the first keyframe put
  ring_proximal-little_proximal, index_proximal-middle_proximal into each other, deepest 0.70
  mm): middle_abd 21.86 -> 20.03, little_abd -26.76 -> -19.7 deg.
  The object is the 50 mm sphere, not the built-in library's 40 mm sphere (since
  2026-12-21): on the 40 mm one no fit put the little finger's pad within 12 mm of it (four
  17 mm fingertips side by side need more than its 62.8 mm half circumference); on
  prim_sphere_50, `plan pad --spec
  --seed 1` (seeds 0, 2, 3 left the index's pad 71-79 deg off): `library check --spec` PASS,
  drift 3.0 mm, rotation 5.9 deg, epsilon 0.41, weakest contact 3.59 N, release shift 4.2
  mm; the robustness experiment's two palm-shifted repeats (0.5 mm, guarded) pass too.
