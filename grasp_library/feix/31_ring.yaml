# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #31 Ring: pad grasp planned by `dexgrasp plan pad` (kinematic),
# then checked in simulation. Frames and units: grasp_library/README.md.
feix: {id: 31, name: Ring, category: power, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: prim_ring
hand_pose:            # the palm frame in the object frame
  position_mm: [-44.85, -134.98, 25.48]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {middle_mcp: 35.77, middle_pip: 27.64, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85, thumb_abd: 50.88, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -11.44, index_mcp: 0.0, index_pip: 17.35}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 50.88, thumb_cmc: 3.17, thumb_mcp: 2.08, thumb_ip: 2.05, index_abd: -11.52, index_mcp: 20.87, index_pip: 42.35, middle_mcp: 110.0, middle_pip: 85.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 28.17, thumb_mcp: 27.08, thumb_ip: 27.05, index_mcp: 45.87, index_pip: 67.35, index_abd: -11.52}}
expected_contacts:
  - {vf: 1, links: [thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1}
notes: >-
  Feix #31 Ring: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic, python-fcl):
  pads {'thumb': 1.24, 'index': 1.01} mm from the object's surface (target 1), pad normals
  {'thumb': 34.8, 'index': 11.7} deg off the direction to it, worst penetration 0 mm,
  opposition gap 0.749; pregrasp opened 25 deg, approach offset [-40, 0, 0] mm (least sweep
  clearance 0.6 mm), squeeze 12 deg past the grasp. Approach cleared by `dexgrasp plan
  approach` (margin 2.5 mm, palm 0.5 mm; closest +0.6 mm before, +2.5 mm after): opened the
  pregrasp middle x0.34. Approach cleared by `dexgrasp plan approach` (margin 2.5 mm, palm 0.5
  mm; closest +1.6 mm before, +2.5 mm after): opened the pregrasp middle x0.96. Tuned by
  `dexgrasp plan tune` (protocol dexgrasp, seed 0, 8 screened rollouts): squeeze 25 deg,
  offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg, object centred between the
  tips; full-protocol result PASS. Pregrasp cleared by `dexgrasp plan pregrasp` (clearance 0.5
  mm; the first keyframe put none overlapping into each other, deepest -0.49 mm): index_abd
  -11.52 -> -11.44 deg.
