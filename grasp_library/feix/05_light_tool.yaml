# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #5 Light Tool: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 5, name: Light Tool, category: power, opposition: palm, virtual_fingers: "2-5", thumb: adducted, vf3: "(1)"}
object: prim_tool_handle
hand_pose:            # the palm frame in the object frame
  position_mm: [-29.65, -93.15, -16.58]
  rpy_deg: [-80.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 5, thumb_cmc: 70, index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 6.25}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 25.57, index_mcp: 81.12, index_pip: 89, middle_mcp: 66.14, middle_pip: 89.02, ring_mcp: 36.19, ring_pip: 89, little_mcp: 20.81, little_pip: 80.51, thumb_mcp: 34.69, thumb_ip: 33.39}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 15.57, thumb_mcp: 44.69, thumb_ip: 43.39, index_mcp: 91.12, index_pip: 89.02, middle_mcp: 76.14, middle_pip: 89.02, ring_mcp: 46.19, ring_pip: 89.02, little_mcp: 30.81, little_pip: 89.02}}
expected_contacts:
  - {vf: 1, links: [palm], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
  - {vf: 3, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1, min_digits: 1}
notes: >-
  Light tool: a 25 mm rounded handle held obliquely in the fingers against the palm, the
  adducted thumb (optional VF3) resting on the side of the handle. Kinematic search: links
  within 1 mm of the object at the grasp keyframe: index_proximal, little_distal,
  little_middle, little_proximal, middle_proximal, palm, ring_proximal, thumb_distal. Approach
  cleared by `dexgrasp plan approach` (margin 2.5 mm, palm 0.5 mm; closest -2.7 mm before,
  +0.5 mm after): opened the pregrasp little x0.63; moved the grasp pose 3.0 mm back along the
  approach. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 1, 8 screened rollouts):
  squeeze file deg, offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg, squeeze
  10 deg past where thumb_cmc, index_mcp, middle_mcp, ring_mcp, little_mcp, little_pip
  stalled; full-protocol result FAIL: VF1: 0 of ['palm'] touch the object (none; digits none),
  need 1 link(s) on 1 digit(s).
