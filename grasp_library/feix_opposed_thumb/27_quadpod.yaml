# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #27 Quadpod on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` (on a 30 mm sphere);
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 27, name: Quadpod, category: precision, opposition: pad, virtual_fingers: "2-4", thumb: abducted}
object: prim_sphere_30
hand_pose:            # the palm frame in the object frame
  position_mm: [-85.41, -12.42, -127.04]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 59.56, thumb_cmc: 8.78, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: 7.95, index_mcp: 70.28, index_pip: 0.0, middle_abd: 11.26, middle_mcp: 71.32, middle_pip: 0.0, ring_abd: -13.55, ring_mcp: 61.43, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 59.56, thumb_cmc: 33.78, thumb_mcp: 0.04, thumb_ip: 0.01, index_abd: 0.26, index_mcp: 95.28, index_pip: 9.04, middle_abd: 11.26, middle_mcp: 96.32, middle_pip: 1.27, ring_abd: -19.11, ring_mcp: 86.43, ring_pip: 7.26, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 59.56, thumb_cmc: 45.78, thumb_mcp: 12.04, thumb_ip: 12.01, index_abd: 0.26, index_mcp: 107.28, index_pip: 21.04, middle_abd: 11.26, middle_mcp: 108.32, middle_pip: 13.27, ring_abd: -19.11, ring_mcp: 98.43, ring_pip: 19.26, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal, ring_distal], min: 3, min_digits: 3}
notes: >-
  Feix #27 Quadpod: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic, python-fcl):
  pads {'thumb': 1.57, 'index': 3.34, 'middle': 0.74, 'ring': 3.76} mm from the object's
  surface (target 1), pad normals {'thumb': 7.8, 'index': 64.4, 'middle': 6.3, 'ring': 71.4}
  deg off the direction to it, worst penetration 2.94 mm, opposition gap 0, the other fingers
  open; pregrasp opened 25 deg, approach offset [-40.0, 0.0, 0.0] mm (least sweep clearance
  2.8 mm), squeeze 12 deg past the grasp. The object is the 30 mm sphere, not the built-in
  library's 20 mm one: planned on the 20 mm sphere (`plan pad`, then `plan tune --spec`), the
  four pads stayed 1.9-9.2 mm off it and the sphere was lost. `dexgrasp library check --spec`
  (protocol dexgrasp): PASS, drift 3.6 mm, rotation 6.7 deg, epsilon 0.34, weakest contact 2.2
  N (ring_distal); the sphere moves 12.1 mm and turns 17 deg when the fixture lets go (release
  shift), and the squeeze presses the fingers together with 131 N (hand self-contact): not a
  clean pinch. `plan settle` (2 rounds) staged where it settled lost the pass (both rounds
  fail), so it is kept as planned. With the palm moved 1 mm along palm +x, -x, +y or -y (four
  `library check --spec` runs) it passes 1 of 4 (the other three lose a finger's contact): a
  pass by a thread. Pregrasp cleared by `dexgrasp plan pregrasp` (clearance 0.5 mm; the first
  keyframe put index_distal-middle_distal, index_middle-middle_middle,
  middle_distal-ring_distal, middle_middle-ring_distal, middle_middle-ring_middle,
  middle_proximal-ring_middle, index_proximal-middle_proximal, middle_proximal-ring_proximal
  into each other, deepest 2.86 mm): index_abd 0.26 -> 7.95, ring_abd -19.11 -> -13.55 deg.
