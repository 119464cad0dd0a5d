# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #11 Power Sphere on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb` and `plan tune --spec` and `plan approach --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 11, name: Power Sphere, category: power, opposition: palm, virtual_fingers: "2-5", thumb: abducted}
object: prim_sphere_70
hand_pose:            # the palm frame in the object frame
  position_mm: [-52.6, 12.5, -72.5]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_abd: 25, index_mcp: 10, middle_abd: 8, middle_mcp: 10, ring_abd: 8, ring_mcp: 10, little_abd: 25, little_mcp: 10, thumb_abd: -60.0, thumb_cmc: 9.85, thumb_mcp: 0.0, thumb_ip: 5.95}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 120, index_pip: 75.3, middle_mcp: 120, middle_pip: 45.7, ring_mcp: 91.1, ring_pip: 40.1, little_mcp: 82.2, little_pip: 41, thumb_abd: -60.0, thumb_cmc: 85.96, thumb_mcp: 32.3, thumb_ip: 80.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 120, index_pip: 79.3, middle_mcp: 120, middle_pip: 49.7, ring_mcp: 95.1, ring_pip: 44.1, little_mcp: 86.2, little_pip: 45, thumb_abd: -60.0, thumb_cmc: 80.07, thumb_mcp: 35.4, thumb_ip: 80.0}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 2}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Power sphere: a 70 mm sphere in the palm, fingers spread and wrapped around it, the abducted
  thumb closing from below. Ported from grasp_library/feix by `dexgrasp plan thumb` (the
  thumb's four actuators re-solved for this hand so its pad lands where the built-in thumb put
  it: worst keyframe pad error 43.2 mm, pad normal 56.5 deg, thumb penetration 0 mm; the
  fingers, palm pose and object kept). Approach cleared by `dexgrasp plan approach` (margin
  1.6 mm, palm 0.5 mm; closest +0.2 mm before, +0.6 mm after): opened the pregrasp thumb
  x0.10. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, hand
  dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 10 screened rollouts): squeeze file deg,
  offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg, approach cleared;
  full-protocol result FAIL: VF1: 0 of ['palm', 'thumb_metacarpal', 'thumb_proximal',
  'thumb_distal'] touch the object (none; digits none), need 2 link(s) on 1 digit(s); VF2: 0
  of ['index_proximal', 'index_middle', 'index_distal', 'middle_proximal', 'middle_middle',
  'middle_distal', 'ring_proximal', 'ring_middle' .... `dexgrasp library check --spec`
  (protocol dexgrasp): FAIL: VF1: 0 of ['palm', 'thumb_metacarpal', 'thumb_proximal',
  'thumb_distal'] touch the object (none; digits none), need 2 link(s) on 1 digit(s); VF2: 0
  of ['index_proximal', 'index_middle', 'index_distal', 'middle_proximal', 'middle_middle',
  'middle_distal' ...
