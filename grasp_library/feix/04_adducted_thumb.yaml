# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #4 Adducted Thumb: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 4, name: Adducted Thumb, category: power, opposition: palm, virtual_fingers: "2-5", thumb: adducted, vf3: "1"}
object: prim_cylinder_adducted
hand_pose:            # the palm frame in the object frame
  position_mm: [-35.1, -87.5, 0.0]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 5, thumb_cmc: 70, index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 10}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 60.26, index_mcp: 95.69, index_pip: 85.81, middle_mcp: 87.6, middle_pip: 77.8, ring_mcp: 59.24, ring_pip: 78.22, little_mcp: 38.8, little_pip: 75.12}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 50.26, thumb_mcp: 12.0, thumb_ip: 12.0, index_mcp: 105.69, index_pip: 89.02, middle_mcp: 97.6, middle_pip: 87.8, ring_mcp: 69.24, ring_pip: 88.22, little_mcp: 48.8, little_pip: 85.12}}
expected_contacts:
  - {vf: 1, links: [palm], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
  - {vf: 3, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1, min_digits: 1}
notes: >-
  Adducted-thumb wrap of a 35 mm cylinder: palm and wrapped fingers oppose (VF1 palm, VF2
  2-5); the adducted thumb (VF3) lies along the object and presses its side instead of
  wrapping around it. Kinematic search: links within 1 mm of the object at the grasp keyframe:
  index_distal, index_proximal, little_distal, little_proximal, middle_distal,
  middle_proximal, palm, ring_distal, ring_proximal, thumb_distal. Tuned by `dexgrasp plan
  tune` (protocol dexgrasp, seed 1, 4 screened rollouts): squeeze file deg, offset (0.0, 0.0,
  0.0) mm, finger abduction x1, thumb_abd +0 deg, index closed +8 deg further, squeeze 10 deg
  past where thumb_cmc, index_mcp, index_pip, middle_mcp, middle_pip, ring_mcp, ring_pip,
  little_mcp, little_pip stalled; full-protocol result PASS.
