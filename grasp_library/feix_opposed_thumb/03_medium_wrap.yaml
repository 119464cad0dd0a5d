# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #3 Medium Wrap on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 3, name: Medium Wrap, category: power, opposition: palm, virtual_fingers: "2-5", thumb: abducted}
object: prim_cylinder_medium
hand_pose:            # the palm frame in the object frame
  position_mm: [-40.0, -86.9, -31.6]
  rpy_deg: [-70.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 5.73, thumb_abd: -60.0, thumb_cmc: 93.93, thumb_mcp: 0.0, thumb_ip: 61.14}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 91.6, index_pip: 66, middle_mcp: 65.8, middle_pip: 67.2, ring_mcp: 34.4, ring_pip: 61.5, little_mcp: 19.2, little_pip: 35.1, thumb_abd: -60.0, thumb_cmc: 41.36, thumb_mcp: 50.56, thumb_ip: 80.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 103.6, index_pip: 78.0, middle_mcp: 77.8, middle_pip: 79.2, ring_mcp: 46.4, ring_pip: 73.5, little_mcp: 31.2, little_pip: 47.1, thumb_abd: -60.0, thumb_cmc: 30.28, thumb_mcp: 57.31, thumb_ip: 80.0}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 2}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Medium wrap: a 45 mm cylinder held diagonally across the palm (about 20 deg off the radial-
  ulnar line), fingers wrapped, abducted thumb closing on the proximal side. Ported from
  grasp_library/feix by `dexgrasp plan thumb` (the thumb's four actuators re-solved for this
  hand so its pad lands where the built-in thumb put it: worst keyframe pad error 46.9 mm, pad
  normal 60.6 deg, thumb penetration 0 mm; the fingers, palm pose and object kept). `dexgrasp
  library check --spec` (protocol dexgrasp): PASS, drift 1.3 mm, rotation 1.4 deg, epsilon
  0.328.
