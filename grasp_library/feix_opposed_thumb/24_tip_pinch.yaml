# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #24 Tip Pinch on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# planned afresh by `dexgrasp plan pad --seed 3` on the fingertips (`region: tip`), then `plan settle`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 24, name: Tip Pinch, category: precision, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: prim_sphere_20
hand_pose:            # the palm frame in the object frame
  position_mm: [-34.38, -49.63, -130.37]
  rpy_deg: [-10.55, -46.61, -77.73]
approach:
  offset_mm: [0.0, 0.0, -40.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0, thumb_abd: 40.93, thumb_cmc: 14.79, thumb_mcp: 26.74, thumb_ip: 58.13, index_abd: -3.88, index_mcp: 0.0, index_pip: 51.45}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0, thumb_abd: 40.93, thumb_cmc: 10.1, thumb_mcp: 44.21, thumb_ip: 35.12, index_abd: -9.06, index_mcp: 23.88, index_pip: 54.78}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 40.93, thumb_cmc: 7.6, thumb_mcp: 52.15, thumb_ip: 23.12, index_abd: -9.06, index_mcp: 35.88, index_pip: 56.38}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1, region: tip}
  - {vf: 2, links: [index_distal], min: 1, min_digits: 1, region: tip}
notes: >-
  Tip pinch: the 20 mm sphere held between the fingertips of the thumb and the index, the
  other fingers open. The object is the 20 mm sphere, not the built-in library's 6 mm bead: on
  the bead the fingertip plans either lose it (the thumb never presses) or hold it turning
  34-44 deg with the thumb's approach pressing it 1.1-1.9 N. Both contact groups are `region:
  tip`, so the contacts must be on the fingertips (the distal half of the tip dome), not the
  pads: #33's pad pinch of the same sphere fails that rule. Feix #24 Tip Pinch: fingertip
  grasp planned by `dexgrasp plan pad` (seed 3; kinematic, python-fcl; fingertip domes on the
  object, the contact up the dome by thumb 47 deg, index 54 deg): pads {'thumb': 1.0, 'index':
  1.0} mm from the object's surface (target 1), pad normals {'thumb': 0.0, 'index': 0.0} deg
  off the direction to it, worst penetration 0 mm, opposition gap 0.034; pregrasp opened 25
  deg, approach offset [0.0, 0.0, -40.0] mm (least sweep clearance 0.8 mm), squeeze 12 deg
  past the grasp. As planned it passed (drift 0.9 mm, rotation 2.7 deg, fingertips 6.1 N, 4 of
  4 with the palm moved 1 mm), but the thumb barely touched at the end of the squeeze (0.01 N,
  object fixed) and the index pressed the sphere onto it once the fixture let go (release
  shift 1.3 mm). Re-staged by `dexgrasp plan settle` (protocol dexgrasp, round 1) where that
  grasp settled: the hand pose moved 22.7 mm and turned 8.9 deg (the sphere turned in the
  pinch, and the palm, about 140 mm away, swings with it). `dexgrasp library check --spec`
  (protocol dexgrasp): PASS, drift 0.8 mm, rotation 4.2 deg, both fingertips 5.3 N (6.8 and
  6.0 N at the end of the squeeze), release shift 0.46 mm, epsilon 0 (two contacts resist no
  torque about the line between them). The contacts sit 71 deg (thumb, with the ulnar side of
  its tip) and 59 deg (index) up their domes. The index's proximal phalanx presses the middle
  finger's with 6.5 N. With the palm moved 1 mm along palm +-x and +-y it passes 4 of 4
  (fingertips 5.4-6.6 N). Pregrasp cleared by `dexgrasp plan pregrasp` (clearance 0.5 mm; the
  first keyframe put index_middle-middle_middle, index_proximal-middle_proximal,
  index_middle-middle_proximal into each other, deepest 1.45 mm): index_abd -9.06 -> -3.88
  deg.
