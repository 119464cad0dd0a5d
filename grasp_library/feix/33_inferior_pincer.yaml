# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #33 Inferior Pincer: first-guess posture (kinematic contact search, not yet
# tuned in simulation). Frames and units: grasp_library/README.md.
feix: {id: 33, name: Inferior Pincer, category: precision, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: prim_bead_6
hand_pose:            # the palm frame in the object frame
  position_mm: [-18.2, -54.5, -130.3]
  rpy_deg: [6.2, -40.4, -99.6]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60, thumb_cmc: 2, index_mcp: 8, index_pip: 18, middle_mcp: 110, middle_pip: 85, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 7.1, index_mcp: 23.5, index_pip: 52.9}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 11.1, index_mcp: 27.5, index_pip: 56.9}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal], min: 1, min_digits: 1}
notes: >-
  Inferior pincer: a 6 mm bead between the thumb pad and the pad of a less curled index
  finger (pads rather than tips); other fingers curled away. Kinematic search: links within
  1 mm of the object at the grasp keyframe: index_distal, index_middle, thumb_distal.
