# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #29 Stick on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan thumb --seat`, `plan settle`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 29, name: Stick, category: intermediate, opposition: side, virtual_fingers: "2", thumb: adducted}
object: prim_stick
hand_pose:            # the palm frame in the object frame
  position_mm: [-94.1, 41.39, -138.16]
  rpy_deg: [-72.93, -53.38, -93.61]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_abd: -0.0, index_mcp: 25.69, index_pip: 40.99, middle_abd: -0.0, middle_mcp: 38.4, middle_pip: 29.67, ring_abd: 0.0, ring_mcp: 110, ring_pip: 85, little_abd: 0.0, little_mcp: 110, little_pip: 85, thumb_abd: 0.97, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 30.4, index_pip: 48.5, middle_mcp: 110.0, middle_pip: 85.0, thumb_abd: 0.97, thumb_cmc: 11.8, thumb_mcp: 0.01, thumb_ip: 0.02}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 55.4, index_pip: 73.5, middle_mcp: 110.0, middle_pip: 85.0, thumb_abd: 0.97, thumb_cmc: 19.8, thumb_mcp: 8.01, thumb_ip: 8.02}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1}
notes: >-
  Stick: a 12 mm stick pressed by the thumb against the radial side of the curled index (as in
  the lateral pinch). Ported from grasp_library/feix by `dexgrasp plan thumb --retarget-from`
  (worst keyframe pad error 37.2 mm: the built-in thumb's pad lies where this thumb cannot put
  its own, and the stick was lost), then the thumb seated on the stick by `dexgrasp plan thumb
  --seat` (pad 1.01 mm from the surface, normal 35.1 deg off, penetration 0.06 mm; fingers, palm
  pose and object kept; the approach clear, `plan approach` closest +2.5 mm). That passed the
  default protocol (drift 10.7 mm, rotation 7.2 deg) but only after the stick moved 60.5 mm and
  turned 58 deg in the hand when the fixture let go (release shift), so it was re-staged by
  `dexgrasp plan settle --rounds 3` (protocol dexgrasp): round 3 kept, the hand pose moved 191.7
  mm and turned 91.1 deg to where the grasp settled; release shift 4.4 mm after. The stick is
  now held near its end, the thumb's proximal phalanx pressing it onto the index and middle
  fingertips: drift 14.5 mm, rotation 10.6 deg, epsilon 0.024, weakest contact 2.6 N
  (index_distal); at the squeeze, the stick still fixed, only the thumb touches it, and it
  settles 4.4 mm onto the fingertips. With the palm moved 1 mm along palm +x, -x, +y or -y (four
  `library check --spec` runs) it passes 2 of 4 (+x and +y turn the stick 30-31 deg).
