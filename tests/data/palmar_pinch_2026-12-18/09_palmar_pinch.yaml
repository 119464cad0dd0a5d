# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #9 Palmar Pinch: first-guess posture (kinematic contact search, not yet
# tuned in simulation). Frames and units: grasp_library/README.md.
feix: {id: 9, name: Palmar Pinch, category: precision, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: coin_us_quarter
hand_pose:            # the palm frame in the object frame
  position_mm: [-32.6, -88.9, -100.3]
  rpy_deg: [-17.1, -53.6, -69.1]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60, thumb_ip: 6, index_mcp: 4, index_pip: 30, middle_mcp: 110, middle_pip: 85, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_ip: 17.8, index_mcp: 8.1, index_pip: 61}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_ip: 21.8, index_mcp: 12.1, index_pip: 65}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal], min: 1, min_digits: 1}
notes: >-
  Palmar pinch of a coin between the pads of the thumb and the index finger; the index curls
  mainly at the PIP to bring its pad onto the nearly straight thumb (the hand's opposition,
  cf. the Kapandji solution). Other fingers curled away. Kinematic search: links within 1 mm
  of the object at the grasp keyframe: index_distal, index_middle, middle_proximal,
  thumb_distal.
