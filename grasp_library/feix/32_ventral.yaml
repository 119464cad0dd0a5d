# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #32 Ventral: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 32, name: Ventral, category: intermediate, opposition: side, virtual_fingers: "2", thumb: adducted}
object: prim_stick
hand_pose:            # the palm frame in the object frame
  position_mm: [-6.27, -91.04, -196.55]
  rpy_deg: [24.7, -57.8, -114.5]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60, thumb_cmc: 1.7, index_abd: -0.0, index_mcp: 21.52, index_pip: 34.33, middle_abd: -0.0, middle_mcp: 32.92, middle_pip: 25.44, ring_abd: 0.0, ring_mcp: 110, ring_pip: 85, little_abd: 0.0, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 0.59, index_pip: 70.26, middle_mcp: 110.0, middle_pip: 85.0, thumb_cmc: 17.7, thumb_mcp: 4.3, thumb_ip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_mcp: 14.3, thumb_ip: 10.0, index_mcp: 10.59, index_pip: 80.26, middle_mcp: 110.0, middle_pip: 85.0, thumb_cmc: 17.7}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1}
notes: >-
  Ventral: a 12 mm stick pressed by the adducted thumb against the radial side of the index,
  running along the finger; the other fingers curled away. Kinematic search: links within 1 mm
  of the object at the grasp keyframe: index_distal, thumb_distal. Approach cleared by
  `dexgrasp plan approach` (margin 2.5 mm, palm 0.5 mm; closest -43.7 mm before, +2.6 mm
  after): opened the pregrasp index x0.77, middle x0.30; moved the grasp pose 8.7 mm back
  along the approach. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, 5 screened
  rollouts): squeeze file deg, offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0
  deg, index+thumb closed +16 deg further, squeeze 10 deg past where thumb_mcp, thumb_ip,
  index_mcp, index_pip stalled; full-protocol result FAIL: VF1: 0 of ['thumb_metacarpal',
  'thumb_proximal', 'thumb_distal'] touch the object (none; digits none), need 1 link(s) on 1
  digit(s); VF2: 0 of ['index_proximal', 'index_middle', 'index_distal'] touch the object
  (none; digits none), need 1 link(s) on 1 digit(s); disturbance +x: object prim_stick ....
