# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #15 Fixed Hook on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 15, name: Fixed Hook, category: power, opposition: palm, virtual_fingers: "2-5", thumb: adducted}
object: prim_hook_bar
hand_pose:            # the palm frame in the object frame
  position_mm: [-20.0, -125.0, 0.0]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: -59.13, thumb_cmc: 60.81, thumb_mcp: 0.0, thumb_ip: 51.14}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_pip: 85.2, middle_pip: 85.2, ring_pip: 57.8, little_pip: 25.7, thumb_abd: -59.13, thumb_cmc: 60.81, thumb_mcp: 0.0, thumb_ip: 51.14}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 12.0, index_pip: 89.02, middle_mcp: 12.0, middle_pip: 89.02, ring_mcp: 12.0, ring_pip: 69.8, little_mcp: 12.0, little_pip: 37.7, thumb_abd: -59.13, thumb_cmc: 60.81, thumb_mcp: 0.0, thumb_ip: 51.14}}
expected_contacts:
  - {vf: 2, links: [index_middle, index_distal, middle_middle, middle_distal, ring_middle, ring_distal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Fixed hook: a 20 mm bar hangs in the flexed middle and distal phalanges (MCPs extended,
  PIP/DIP flexed), palm and thumb free; the thumb is tucked across the palm below the bar. The
  bar would hang under gravity: the squeeze only tightens the hook. Ported from
  grasp_library/feix by `dexgrasp plan thumb` (the thumb's four actuators re-solved for this
  hand so its pad lands where the built-in thumb put it: worst keyframe pad error 0.7 mm, pad
  normal 47.1 deg, thumb penetration 0 mm; the fingers, palm pose and object kept). `dexgrasp
  library check --spec` (protocol dexgrasp): FAIL: VF2: 0 of ['index_middle', 'index_distal',
  'middle_middle', 'middle_distal', 'ring_middle', 'ring_distal', 'little_middle',
  'little_distal'] touch the object (none; digits none), need 4 link(s) on 4 digit(s);
  disturbance +x: object prim_hook_bar flung ...
