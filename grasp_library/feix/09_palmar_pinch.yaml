# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #9 Palmar Pinch: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 9, name: Palmar Pinch, category: precision, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: coin_us_quarter
hand_pose:            # the palm frame in the object frame
  position_mm: [-33.92, -0.91, -136.94]
  rpy_deg: [0.461, -28.559, -118.14]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60, thumb_ip: 6, index_mcp: 4, index_pip: 30, middle_mcp: 31.77, middle_pip: 24.54, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_ip: 7.0, index_mcp: 7.25, index_pip: 61.2, middle_mcp: 31.77, middle_pip: 24.54, thumb_mcp: 2.85}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_mcp: 12.85, thumb_ip: 17.0, index_mcp: 17.25, index_pip: 71.2}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal], min: 1, min_digits: 1}
notes: >-
  Palmar pinch of a coin between the pads of the thumb and the index finger; the index curls
  mainly at the PIP to bring its pad onto the nearly straight thumb (the hand's opposition,
  cf. the Kapandji solution); ring and little curled away, the middle finger held half open
  beside the coin. Kinematic first guess (links within 1 mm of the coin at the grasp keyframe:
  index_distal, index_middle, middle_proximal, thumb_distal); until 2026-12-18 its curled
  middle finger shoved the fixed coin with 190 N on the way in (that file is kept in
  tests/data/palmar_pinch_2026-12-18/ as the test suite's lenient positive control). Re-made
  on 2026-12-18: `dexgrasp plan approach` opened the pregrasp middle finger (x0.29) and `plan
  tune` (squeeze 10 deg past where thumb and index stalled) gave a full-protocol pass, but not
  one to ship: its middle finger, curling back to 110/85 deg during the grasp stage, jammed
  against the fixed coin (22 N, 103 N hand self-contact), the coin jumped 12.7 mm into the
  pinch when the fixture let go, and a pregrasp middle MCP of 28, 30, 31, 31.77 or 33 deg
  passed 2 of the 5. This file is that grasp made clean: the coin placed where that pinch held
  it (its settled pose in the palm frame) and the middle finger held at its cleared pregrasp
  throughout. The pads then pinch the coin's rim with 14 N and hold it within 7 mm in all six
  directions, but the coin turns 19-33 deg about the pinch under each push (limit 15 deg): a
  two-pad pinch at the rim of a 1.75 mm coin resists little torque. `plan tune --budget 10`
  (squeeze 12/25 deg, palm offsets, centring, finger spread, thumb post) found nothing better;
  full-protocol result FAIL.
