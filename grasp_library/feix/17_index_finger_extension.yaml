# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #17 Index Finger Extension: derived from #5 Light Tool's tuned posture, tuned in
# simulation by `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 17, name: Index Finger Extension, category: power, opposition: palm, virtual_fingers: "3-5", thumb: adducted, vf3: "2"}
object: prim_tool_handle
hand_pose:            # the palm frame in the object frame
  position_mm: [-30.0, -88.96, 32.22]
  rpy_deg: [-110.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 5, thumb_cmc: 70, index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 6.25}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 25.5, index_mcp: 81.13, index_pip: 0.0, middle_mcp: 74.14, middle_pip: 89.02, ring_mcp: 44.16, ring_pip: 89.02, little_mcp: 20.8, little_pip: 80.5, thumb_mcp: 34.69, thumb_ip: 33.39}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 15.5, thumb_mcp: 44.69, thumb_ip: 43.39, index_mcp: 91.13, index_pip: 0.0, middle_mcp: 84.14, middle_pip: 89.02, ring_mcp: 54.16, ring_pip: 89.02, little_mcp: 30.8, little_pip: 89.02}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 3, min_digits: 3}
  - {vf: 3, links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1, extended: true}
notes: >-
  Index finger extension: the 25 mm handle held obliquely by middle, ring and little (VF2)
  against the thumb's proximal phalanx (VF1; the palm does not touch it), the index out of the
  wrap and extended (PIP crank at 0, so PIP and DIP straight), resting on the handle with its
  proximal phalanx (VF3). Re-made on 2026-12-18 from #5 Light Tool's tuned posture, which
  holds the same handle in all six directions: the index's PIP crank held at 0 and its MCP
  driven to 110 deg, then (`plan tune`'s contact-relative squeeze) to 10 deg past where it
  stalled on the handle (at 81 deg); then the hand pose turned 30 deg about the palm normal
  through the handle's centre (rpy -80 -> -110 deg), towards the diagonal that runs from the
  hypothenar to between thumb and index. The earlier first guess (handle at rpy 35 deg,
  fingers from a kinematic search) lost the handle at release. The handle crosses the extended
  index at about 72 deg instead of lying along it as in Feix's picture: turned 10 or 20 deg
  further (rpy -120, -130) the tune found no pass (the thumb presses the handle on the way in,
  or it is flung at release). Approach cleared by `dexgrasp plan approach` (margin 1.6 mm,
  palm 0.5 mm; closest +0.1 mm before, +0.5 mm after): moved the grasp pose 0.4 mm back along
  the approach. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, 5 screened
  rollouts): middle+ring closed +8 deg further, approach cleared; full-protocol result PASS.
