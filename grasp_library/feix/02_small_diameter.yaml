# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #2 Small Diameter: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 2, name: Small Diameter, category: power, opposition: palm, virtual_fingers: "2-5", thumb: abducted}
object: prim_cylinder_small
hand_pose:            # the palm frame in the object frame
  position_mm: [-32.6, -84.6, -0.8]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 21.0, thumb_cmc: 90, index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 10}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 33.74, thumb_ip: 80, index_mcp: 120, index_pip: 87.5, middle_mcp: 120, middle_pip: 87.49, ring_mcp: 89.23, ring_pip: 89, little_mcp: 58.95, little_pip: 87.15, thumb_abd: 21.0, thumb_mcp: 38.98}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 23.74, thumb_mcp: 48.98, thumb_ip: 80.0, index_mcp: 120.0, index_pip: 89.02, middle_mcp: 120.0, middle_pip: 89.02, ring_mcp: 99.23, ring_pip: 89.02, little_mcp: 68.95, little_pip: 89.02}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Power wrap of a 25 mm cylinder across the top of the palm near the finger bases: the fingers
  close into a fist around it (this hand's fist closes just distal of the palm, so the palm
  contact is marginal). The abducted thumb should close over the cylinder or the index and
  middle middle phalanges; the search did not find a thumb contact, to be tuned. Kinematic
  search: links within 1 mm of the object at the grasp keyframe: index_distal, little_distal,
  little_proximal, middle_distal, ring_distal, ring_proximal. Not reached kinematically: VF1
  (to tune in simulation). Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 1, 2
  screened rollouts): squeeze file deg, offset (0.0, 0.0, 0.0) mm, finger abduction x1,
  thumb_abd +0 deg, squeeze 10 deg past where thumb_cmc, index_pip, middle_pip, ring_mcp,
  little_mcp, little_pip stalled; full-protocol result PASS.
