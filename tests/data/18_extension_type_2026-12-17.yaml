# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #18 Extension Type: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 18, name: Extension Type, category: power, opposition: pad, virtual_fingers: "2-4", thumb: abducted}
object: prim_plate
hand_pose:            # the palm frame in the object frame
  position_mm: [23.0, -155.8, -18.8]
  rpy_deg: [-45.0, -90.0, -45.0]
approach:
  offset_mm: [0, 0, -40]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 30, thumb_cmc: 10, thumb_mcp: 20, index_mcp: 0.8, middle_mcp: 0.8, ring_mcp: 0.8, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 15.7, index_mcp: 5.0, middle_mcp: 5.0, ring_mcp: 5.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 15.7, thumb_mcp: 20.0, thumb_ip: 0.0, index_mcp: 25.0, index_pip: 20.0, middle_mcp: 25.0, middle_pip: 20.0, ring_mcp: 25.0, ring_pip: 20.0}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_middle, index_distal, middle_middle, middle_distal, ring_middle, ring_distal], min: 3, min_digits: 3}
notes: >-
  Extension type: a flat plate held between the extended index, middle and ring pads (under)
  and the thumb (on top, swung onto the plate by the abduction servo); little curled away.
  Approach along the fingers (offset along -z), since a palm-normal approach would sweep the
  plate through the thumb. Kinematic search: links within 1 mm of the object at the grasp
  keyframe: index_distal, middle_distal, ring_distal, thumb_distal. Approach cleared by
  `dexgrasp plan approach` (margin 2.5 mm, palm 0.5 mm; closest -26.1 mm before, +2.5 mm
  after): opened the pregrasp index x0.16, middle x0.16, ring x0.16. Tuned by `dexgrasp plan
  tune` (protocol dexgrasp, seed 0, 6 screened rollouts): squeeze file deg, offset (-2.7, 0.0,
  1.2) mm, finger abduction x1, thumb_abd +0 deg; full-protocol result FAIL: VF2: 2 of
  ['index_middle', 'index_distal', 'middle_middle', 'middle_distal', 'ring_middle',
  'ring_distal'] touch the object (middle_distal, ring_distal; digits middle, ring), need 3
  link(s) on 3 digit(s).
