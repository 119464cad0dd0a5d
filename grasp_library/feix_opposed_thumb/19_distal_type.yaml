# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #19 Distal Type on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 19, name: Distal Type, category: power, opposition: pad, virtual_fingers: "2-5", thumb: abducted}
object: prim_scissors_large
hand_pose:            # the palm frame in the object frame
  position_mm: [-16.0, 50.0, -146.0]
  rpy_deg: [0.0, 0.0, -90.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 10, thumb_abd: -45.3, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 54.38}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 19, index_pip: 17.9, middle_mcp: 22.6, middle_pip: 12.6, ring_mcp: 44.2, ring_pip: 68.4, little_mcp: 109, little_pip: 89, thumb_abd: -22.59, thumb_cmc: 16.53, thumb_mcp: 0.0, thumb_ip: 58.35}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 23, index_pip: 21.9, middle_mcp: 26.6, middle_pip: 16.6, ring_mcp: 48.2, ring_pip: 72.4, little_mcp: 113, little_pip: 89, thumb_abd: 10.5, thumb_cmc: 32.57, thumb_mcp: 0.0, thumb_ip: 61.87}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_middle, index_distal, middle_middle, middle_distal, ring_middle, ring_distal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Distal type (scissors): first guess only holds the scissors' ring handles between the thumb
  and finger pads; threading thumb and fingers through the rings needs tuning in simulation.
  Ported from grasp_library/feix by `dexgrasp plan thumb` (the thumb's four actuators
  re-solved for this hand so its pad lands where the built-in thumb put it: worst keyframe pad
  error 3.7 mm, pad normal 79.1 deg, thumb penetration 0.39 mm; the fingers, palm pose and
  object kept). `dexgrasp library check --spec` (protocol dexgrasp): FAIL: approach presses
  the object with 4.9 N > 1 N (thumb_proximal); VF1: 0 of ['thumb_metacarpal',
  'thumb_proximal', 'thumb_distal'] touch the object (none; digits none), need 1 link(s) on 1
  digit(s); VF2: 0 of ['index_middle', 'index_distal', 'middle_middle' ...
