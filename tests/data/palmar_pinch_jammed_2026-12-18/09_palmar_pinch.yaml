# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #9 Palmar Pinch: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 9, name: Palmar Pinch, category: precision, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: coin_us_quarter
hand_pose:            # the palm frame in the object frame
  position_mm: [-32.6, -88.9, -100.3]
  rpy_deg: [-17.1, -53.6, -69.1]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60, thumb_ip: 6, index_mcp: 4, index_pip: 30, middle_mcp: 31.77, middle_pip: 24.54, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_ip: 7.0, index_mcp: 7.25, index_pip: 61.2, middle_mcp: 110.0, middle_pip: 85.0, thumb_mcp: 2.85}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_mcp: 12.85, thumb_ip: 17.0, index_mcp: 17.25, index_pip: 71.2}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal], min: 1, min_digits: 1}
notes: >-
  Palmar pinch of a coin between the pads of the thumb and the index finger; the index curls
  mainly at the PIP to bring its pad onto the nearly straight thumb (the hand's opposition,
  cf. the Kapandji solution). Other fingers curled away. Kinematic search: links within 1 mm
  of the object at the grasp keyframe: index_distal, index_middle, middle_proximal,
  thumb_distal. Approach cleared by `dexgrasp plan approach` (margin 1.6 mm, palm 0.5 mm;
  closest -0.6 mm before, +1.6 mm after): opened the pregrasp middle x0.29. Tuned by `dexgrasp
  plan tune` (protocol dexgrasp, seed 1, 2 screened rollouts): squeeze file deg, offset (0.0,
  0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg, squeeze 10 deg past where thumb_mcp,
  thumb_ip, index_mcp, index_pip stalled; full-protocol result PASS.
