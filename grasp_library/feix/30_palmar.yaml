# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #30 Palmar: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 30, name: Palmar, category: power, opposition: palm, virtual_fingers: "2-5", thumb: adducted}
object: prim_plate
hand_pose:            # the palm frame in the object frame
  position_mm: [60.0, -43.0, -21.5]
  rpy_deg: [-45.0, -90.0, -45.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 10}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 10.29, index_pip: 73.63, middle_mcp: 108.82, middle_pip: 89, ring_mcp: 60.36, ring_pip: 89, little_mcp: 35.49, little_pip: 89, thumb_mcp: 0.01, thumb_ip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_mcp: 5.01, thumb_ip: 5.0, index_mcp: 15.29, index_pip: 78.63, middle_mcp: 113.82, middle_pip: 89.02, ring_mcp: 65.36, ring_pip: 89.02, little_mcp: 40.49, little_pip: 89.02}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Palmar: a flat plate pressed against the palm by the fingers curled over its distal edge,
  the plate shifted ulnarly so that the adducted thumb (at rest) stays beside its radial edge.
  Why it cannot pass on this hand (a kinematic sweep of each finger's MCP and PIP actuators,
  2026-12-18): no fingertip pad that faces the palm (pad normal within 45 deg of palm -x) over
  the palm (proximal of its MCP) comes closer than 28.3 mm to the palm face, and no pad that
  faces palm-ward at all closer than 12.9 mm, so the fingers cannot press the 8 mm plate onto
  the palm: an object pressed there by the fingertips must be about 28 mm thick or more. The
  resting thumb lies in the index finger's flexion path, so the index stops on the thumb: to
  be tuned (e.g. thumb slightly abducted). Kinematic search: links within 1 mm of the object
  at the grasp keyframe: little_proximal, middle_proximal, palm, ring_proximal. The search
  found no posture free of self-collision or approach collision; tune before use. Approach
  cleared by `dexgrasp plan approach` (margin 2.5 mm, palm 0.5 mm; closest -3.4 mm before,
  +0.5 mm after): moved the grasp pose 3.9 mm back along the approach. Tuned by `dexgrasp plan
  tune` (protocol dexgrasp, seed 0, 5 screened rollouts): squeeze file deg, offset (0.0, 0.0,
  0.0) mm, finger abduction x1, thumb_abd +0 deg, squeeze 5 deg past where thumb_mcp,
  thumb_ip, index_mcp, index_pip, middle_mcp, ring_mcp, little_mcp stalled; full-protocol
  result FAIL: VF1: 0 of ['palm', 'thumb_metacarpal', 'thumb_proximal', 'thumb_distal'] touch
  the object (none; digits none), need 1 link(s) on 1 digit(s); VF2: 0 of ['index_proximal',
  'index_middle', 'index_distal', 'middle_proximal', 'middle_middle', 'middle_distal',
  'ring_proximal', 'ring_middle' ....
