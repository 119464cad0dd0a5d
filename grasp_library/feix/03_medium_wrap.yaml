# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #3 Medium Wrap: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 3, name: Medium Wrap, category: power, opposition: palm, virtual_fingers: "2-5", thumb: abducted}
object: prim_cylinder_medium
hand_pose:            # the palm frame in the object frame
  position_mm: [-40.0, -86.9, -31.6]
  rpy_deg: [-70.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 33.0, thumb_cmc: 90, index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 5.73}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 52.8, thumb_ip: 80, index_mcp: 91.6, index_pip: 66, middle_mcp: 65.8, middle_pip: 67.2, ring_mcp: 34.4, ring_pip: 61.5, little_mcp: 19.2, little_pip: 35.1, thumb_abd: 33.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 40.8, thumb_mcp: 12.0, thumb_ip: 80.0, index_mcp: 103.6, index_pip: 78.0, middle_mcp: 77.8, middle_pip: 79.2, ring_mcp: 46.4, ring_pip: 73.5, little_mcp: 31.2, little_pip: 47.1}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 2}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Medium wrap: a 45 mm cylinder held diagonally across the palm (about 20 deg off the radial-
  ulnar line), fingers wrapped, abducted thumb closing on the proximal side. Kinematic search:
  links within 1 mm of the object at the grasp keyframe: index_distal, index_proximal,
  little_middle, little_proximal, middle_distal, middle_proximal, palm, ring_distal,
  ring_middle, ring_proximal, thumb_proximal. Tuned by `dexgrasp plan tune` (protocol
  dexgrasp, seed 1, 7 screened rollouts): squeeze 12 deg, offset (0.0, 0.0, 0.0) mm, finger
  abduction x1, thumb_abd -12 deg; full-protocol result PASS. Approach cleared by `dexgrasp
  plan approach` (margin 2.5 mm, palm 0.5 mm; closest -3.4 mm before, +0.5 mm after): opened
  the pregrasp little x0.57; moved the grasp pose 3.9 mm back along the approach.
