# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #20 Writing Tripod on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb` and `plan approach --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 20, name: Writing Tripod, category: precision, opposition: side, virtual_fingers: "3", thumb: abducted}
object: prim_rod_pen
hand_pose:            # the palm frame in the object frame
  position_mm: [-83.11, -86.58, -66.31]
  rpy_deg: [-49.7, 2.2, -18.3]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_mcp: 4, index_pip: 30, middle_abd: -2.5, middle_mcp: 8, middle_pip: 35.6, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85, thumb_abd: -47.59, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 52.23}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 10.1, index_pip: 75.8, middle_mcp: 10.1, middle_pip: 45.1, thumb_abd: 60.0, thumb_cmc: 55.85, thumb_mcp: 0.0, thumb_ip: 66.6}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 50.1, index_pip: 89.02, middle_mcp: 50.1, middle_pip: 85.1, thumb_abd: 3.09, thumb_cmc: 0.3, thumb_mcp: 77.61, thumb_ip: 43.85}}
expected_contacts:
  - {vf: 1, links: [thumb_distal, thumb_proximal], min: 1}
  - {vf: 2, links: [middle_middle, middle_distal], min: 1, min_digits: 1}
notes: >-
  Writing tripod: a pen between the thumb pad and the middle finger (VF2), the index pad on
  top (the taxonomy lists only VF1 thumb and VF2 middle, so the index contact is not listed);
  ring and little curled away. Ported from grasp_library/feix by `dexgrasp plan thumb` (the
  thumb's four actuators re-solved for this hand so its pad lands where the built-in thumb put
  it: worst keyframe pad error 25.5 mm, pad normal 106.9 deg, thumb penetration 1.67 mm; the
  fingers, palm pose and object kept). Approach cleared by `dexgrasp plan approach` (margin
  1.6 mm, palm 0.5 mm; closest -3.2 mm before, +1.6 mm after): moved the grasp pose 4.9 mm
  back along the approach. `dexgrasp library check --spec` (protocol dexgrasp): FAIL: VF1: 0
  of ['thumb_distal', 'thumb_proximal'] touch the object (none; digits none), need 1 link(s)
  on 1 digit(s); VF2: 0 of ['middle_middle', 'middle_distal'] touch the object (none; digits
  none), need 1 link(s) on 1 digit(s); disturbance +x: object ...
