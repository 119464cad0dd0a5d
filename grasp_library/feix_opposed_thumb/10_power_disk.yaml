# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #10 Power Disk on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 10, name: Power Disk, category: power, opposition: palm, virtual_fingers: "2-5", thumb: abducted}
object: prim_disc_70
hand_pose:            # the palm frame in the object frame
  position_mm: [92.5, 0.0, -25.1]
  rpy_deg: [0.0, -90.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_abd: 25, index_mcp: 10, middle_abd: 8, middle_mcp: 10, ring_abd: 8, ring_mcp: 10, little_abd: 25, little_mcp: 10, thumb_abd: -60.0, thumb_cmc: 94.13, thumb_mcp: 0.0, thumb_ip: 56.83}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 26.2, index_pip: 89, middle_mcp: 16.5, middle_pip: 89, ring_mcp: 13.9, ring_pip: 67.5, little_mcp: 18.2, little_pip: 87.2, thumb_abd: -60.0, thumb_cmc: 33.33, thumb_mcp: 49.41, thumb_ip: 80.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 30.2, index_pip: 89, middle_mcp: 20.5, middle_pip: 89, ring_mcp: 17.9, ring_pip: 71.5, little_mcp: 22.2, little_pip: 89, thumb_abd: -60.0, thumb_cmc: 28.08, thumb_mcp: 49.79, thumb_ip: 80.0}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 2}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Power disk: a 70 mm disc flat on the palm, the spread fingers curl over its rim and press
  the outer face; the abducted thumb braces the rim on the proximal-radial side. Ported from
  grasp_library/feix by `dexgrasp plan thumb` (the thumb's four actuators re-solved for this
  hand so its pad lands where the built-in thumb put it: worst keyframe pad error 43.2 mm, pad
  normal 56.5 deg, thumb penetration 0 mm; the fingers, palm pose and object kept). `dexgrasp
  library check --spec` (protocol dexgrasp): PASS, drift 0.9 mm, rotation 1.7 deg, epsilon
  0.311.
