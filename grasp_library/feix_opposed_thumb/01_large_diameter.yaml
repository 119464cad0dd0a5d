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
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 67.0, index_pip: 39.56, middle_mcp: 67.0, middle_pip: 39.55, ring_mcp: 49.72, ring_pip: 40.59, little_mcp: 11.47, little_pip: 57.54, thumb_abd: -60.0, thumb_cmc: 80.35, thumb_mcp: 63.46, thumb_ip: 80.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 72.0, index_pip: 44.56, middle_mcp: 72.0, middle_pip: 44.55, ring_mcp: 54.72, ring_pip: 45.59, little_mcp: 16.47, little_pip: 62.54, thumb_abd: -60.0, thumb_cmc: 75.35, thumb_mcp: 65.81, thumb_ip: 80.0}}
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
  dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 3 screened rollouts): squeeze file deg,
  offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg, squeeze 5 deg past where
  thumb_cmc, index_mcp, index_pip, middle_mcp, middle_pip, ring_mcp, ring_pip, little_mcp,
  little_pip stalled; full-protocol result PASS.
