# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #1 Large Diameter on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 1, name: Large Diameter, category: power, opposition: palm, virtual_fingers: "2-5", thumb: abducted}
object: prim_cylinder_large
hand_pose:            # the palm frame in the object frame
  position_mm: [-55.1, -85.0, 0.0]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 10, thumb_abd: -60.0, thumb_cmc: 86.37, thumb_mcp: 20.36, thumb_ip: 80.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 69.6, index_pip: 38.9, middle_mcp: 69.6, middle_pip: 38.9, ring_mcp: 52.2, ring_pip: 39.8, little_mcp: 53.5, little_pip: 54.6, thumb_abd: -60.0, thumb_cmc: 66.12, thumb_mcp: 63.46, thumb_ip: 80.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 73.6, index_pip: 42.9, middle_mcp: 73.6, middle_pip: 42.9, ring_mcp: 56.2, ring_pip: 43.8, little_mcp: 57.5, little_pip: 58.6, thumb_abd: -60.0, thumb_cmc: 59.37, thumb_mcp: 65.81, thumb_ip: 80.0}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 2}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Power wrap of a 75 mm cylinder lying across the palm (axis along the palm's radial-ulnar
  direction). The four fingers wrap from the distal side with proximal, middle and distal
  phalanges; the abducted thumb comes from below (flexed out in front of the palm, CMC opening
  back onto the object) and closes the wrap on the proximal side. Ported from
  grasp_library/feix by `dexgrasp plan thumb` (the thumb's four actuators re-solved for this
  hand so its pad lands where the built-in thumb put it: worst keyframe pad error 69.9 mm, pad
  normal 92.2 deg, thumb penetration 0 mm; the fingers, palm pose and object kept). Tuned by
  `dexgrasp plan tune` (protocol dexgrasp, seed 0, hand
  dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 10 screened rollouts): squeeze file deg,
  offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg, little closed +16 deg
  further; full-protocol result FAIL: VF1: 1 of ['palm', 'thumb_metacarpal', 'thumb_proximal',
  'thumb_distal'] touch the object (thumb_metacarpal; digits thumb), need 2 link(s) on 1
  digit(s). `dexgrasp library check --spec` (protocol dexgrasp): FAIL: VF1: 1 of ['palm',
  'thumb_metacarpal', 'thumb_proximal', 'thumb_distal'] touch the object (thumb_metacarpal;
  digits thumb), need 2 link(s) on 1 digit(s).
