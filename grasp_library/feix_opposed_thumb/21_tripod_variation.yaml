# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #21 Tripod Variation on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 21, name: Tripod Variation, category: intermediate, opposition: side, virtual_fingers: "3-4", thumb: abducted}
object: prim_rod_pen
hand_pose:            # the palm frame in the object frame
  position_mm: [-3.2, -109.6, -56.3]
  rpy_deg: [-40.8, 22.1, 47.9]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_mcp: 30, index_pip: 30, middle_abd: -10, middle_mcp: 16, middle_pip: 24, ring_abd: 10, ring_mcp: 16, ring_pip: 30, little_mcp: 110, little_pip: 85, thumb_abd: -40.7, thumb_cmc: 0.0, thumb_mcp: 10.57, thumb_ip: 52.93}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {middle_mcp: 62.5, middle_pip: 85.8, ring_mcp: 36.9, ring_pip: 55.2, thumb_abd: 28.58, thumb_cmc: 14.29, thumb_mcp: 48.61, thumb_ip: 49.2}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {middle_mcp: 74.5, middle_pip: 89.02, ring_mcp: 48.9, ring_pip: 67.2, thumb_abd: -60.0, thumb_cmc: 12.78, thumb_mcp: 87.98, thumb_ip: 18.69}}
expected_contacts:
  - {vf: 1, links: [thumb_distal, thumb_proximal], min: 1}
  - {vf: 2, links: [middle_middle, middle_distal, ring_middle, ring_distal], min: 2, min_digits: 2}
notes: >-
  Tripod variation: a pen held between the thumb pad and the middle and ring fingers (VF2
  3-4), the index resting on top; little curled away. Weak first guess: the thumb does not
  reach the pen kinematically. Ported from grasp_library/feix by `dexgrasp plan thumb` (the
  thumb's four actuators re-solved for this hand so its pad lands where the built-in thumb put
  it: worst keyframe pad error 41.4 mm, pad normal 58.9 deg, thumb penetration 2.42 mm; the
  fingers, palm pose and object kept). `dexgrasp library check --spec` (protocol dexgrasp):
  FAIL: VF1: 0 of ['thumb_distal', 'thumb_proximal'] touch the object (none; digits none),
  need 1 link(s) on 1 digit(s); VF2: 0 of ['middle_middle', 'middle_distal', 'ring_middle',
  'ring_distal'] touch the object (none; digits none), need 2 link(s) on 2 digit(s) ...
