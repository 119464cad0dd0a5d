# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #23 Adduction Grip on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 23, name: Adduction Grip, category: intermediate, opposition: side, virtual_fingers: "2", thumb: abducted}
object: prim_rod_pen
hand_pose:            # the palm frame in the object frame
  position_mm: [170.0, -17.0, 6.5]
  rpy_deg: [0.0, -90.0, 0.0]
approach:
  offset_mm: [0, 0, -40]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_abd: 60, middle_abd: -50, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85, thumb_abd: -12.93, thumb_cmc: 27.53, thumb_mcp: 0.0, thumb_ip: 57.92}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_abd: 1.2, middle_abd: -8.9, thumb_abd: -12.93, thumb_cmc: 27.53, thumb_mcp: 0.0, thumb_ip: 57.92}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_abd: -2.8, middle_abd: -4.9, thumb_abd: -12.93, thumb_cmc: 27.53, thumb_mcp: 0.0, thumb_ip: 57.92}}
expected_contacts:
  - {vf: 1, links: [middle_middle, middle_distal], min: 1}
  - {vf: 2, links: [index_middle, index_distal], min: 1, min_digits: 1}
notes: >-
  Adduction grip: a pen held between the sides of the index and middle middle phalanges by the
  abduction servos (index ulnar, middle radial), perpendicular to the palm; thumb not
  involved. Approach along the fingers (offset along -z) so the pen enters the spread gap from
  the fingertips. Ported from grasp_library/feix by `dexgrasp plan thumb` (the thumb's four
  actuators re-solved for this hand so its pad lands where the built-in thumb put it: worst
  keyframe pad error 0.9 mm, pad normal 67.1 deg, thumb penetration 0 mm; the fingers, palm
  pose and object kept). `dexgrasp library check --spec` (protocol dexgrasp): PASS, drift 0.1
  mm, rotation 0.1 deg, epsilon 0.107.
