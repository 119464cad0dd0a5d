# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #5 Light Tool on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 5, name: Light Tool, category: power, opposition: palm, virtual_fingers: "2-5", thumb: adducted, vf3: "(1)"}
object: prim_tool_handle
hand_pose:            # the palm frame in the object frame
  position_mm: [-31.65, -91.19, -15.62]
  rpy_deg: [-80.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 6.25, thumb_abd: -60.0, thumb_cmc: 72.39, thumb_mcp: 0.0, thumb_ip: 46.36}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 102.05, index_pip: 89, middle_mcp: 83.71, middle_pip: 89.02, ring_mcp: 48.36, ring_pip: 87.91, little_mcp: 28.79, little_pip: 79.32, thumb_abd: -60.0, thumb_cmc: 42.15, thumb_mcp: 65.21, thumb_ip: 24.94}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 112.05, index_pip: 89.02, middle_mcp: 93.71, middle_pip: 89.02, ring_mcp: 58.36, ring_pip: 89.02, little_mcp: 38.79, little_pip: 89.02, thumb_abd: -60.0, thumb_cmc: 32.15, thumb_mcp: 75.21, thumb_ip: 14.94}}
expected_contacts:
  - {vf: 1, links: [palm], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
  - {vf: 3, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1, min_digits: 1}
notes: >-
  Light tool: a 25 mm rounded handle held obliquely in the fingers against the palm, the
  adducted thumb (optional VF3) resting on the side of the handle. Ported from
  grasp_library/feix by `dexgrasp plan thumb` (the thumb's four actuators re-solved for this
  hand so its pad lands where the built-in thumb put it: worst keyframe pad error 7.1 mm, pad
  normal 48.4 deg, thumb penetration 0.47 mm; the fingers, palm pose and object kept).
  `dexgrasp library check --spec` (protocol dexgrasp): FAIL: VF1: 0 of ['palm'] touch the
  object (none; digits none), need 1 link(s) on 1 digit(s). Tuned by `dexgrasp plan tune`
  (protocol dexgrasp, seed 0, hand dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 8 screened
  rollouts): squeeze file deg, offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0
  deg, squeeze 10 deg past where thumb_cmc, thumb_mcp, thumb_ip, index_mcp, middle_mcp,
  ring_mcp, ring_pip, little_mcp, little_pip stalled; full-protocol result FAIL: VF1: 0 of
  ['palm'] touch the object (none; digits none), need 1 link(s) on 1 digit(s).
