# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #20 Writing Tripod: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 20, name: Writing Tripod, category: precision, opposition: side, virtual_fingers: "3", thumb: abducted}
object: prim_rod_pen
hand_pose:            # the palm frame in the object frame
  position_mm: [-78.45, -88.12, -66.5]
  rpy_deg: [-49.7, 2.2, -18.3]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 32.0, thumb_mcp: 6, index_mcp: 4, index_pip: 30, middle_abd: -2.5, middle_mcp: 8, middle_pip: 35.6, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_mcp: 7.3, index_mcp: 10.1, index_pip: 75.8, middle_mcp: 10.1, middle_pip: 45.1, thumb_abd: 32.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_mcp: 47.3, thumb_ip: 40.0, index_mcp: 50.1, index_pip: 89.02, middle_mcp: 50.1, middle_pip: 85.1}}
expected_contacts:
  - {vf: 1, links: [thumb_distal, thumb_proximal], min: 1}
  - {vf: 2, links: [middle_middle, middle_distal], min: 1, min_digits: 1}
notes: >-
  Writing tripod: a pen between the thumb pad and the middle finger (VF2), the index pad on
  top (the taxonomy lists only VF1 thumb and VF2 middle, so the index contact is not listed);
  ring and little curled away. Kinematic search: links within 1 mm of the object at the grasp
  keyframe: index_distal, middle_distal, thumb_distal. Tuned by `dexgrasp plan tune` (protocol
  dexgrasp, seed 1, 5 screened rollouts): squeeze file deg, offset (0.0, 0.0, 0.0) mm, finger
  abduction x0.5, thumb_abd +0 deg; full-protocol result PASS. Approach cleared by `dexgrasp
  plan approach` (margin 2.5 mm, palm 0.5 mm; closest +0.0 mm before, +2.5 mm after): moved
  the grasp pose 2.5 mm back along the approach.
