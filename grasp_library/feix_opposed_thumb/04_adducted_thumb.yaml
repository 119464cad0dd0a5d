# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #4 Adducted Thumb on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb` and `plan tune --spec` and `plan approach --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 4, name: Adducted Thumb, category: power, opposition: palm, virtual_fingers: "2-5", thumb: adducted, vf3: "1"}
object: prim_cylinder_adducted
hand_pose:            # the palm frame in the object frame
  position_mm: [-47.3, -87.5, 0.0]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 10, thumb_abd: -60.0, thumb_cmc: 72.39, thumb_mcp: 0.0, thumb_ip: 46.36}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 91.5, index_pip: 78.1, middle_mcp: 99.5, middle_pip: 86.1, ring_mcp: 86.5, ring_pip: 89.02, little_mcp: 41.3, little_pip: 75.7, thumb_abd: -60.0, thumb_cmc: 71.19, thumb_mcp: 0.0, thumb_ip: 46.97}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 103.5, index_pip: 89.02, middle_mcp: 111.5, middle_pip: 89.02, ring_mcp: 98.5, ring_pip: 89.02, little_mcp: 53.3, little_pip: 87.7, thumb_abd: -60.0, thumb_cmc: 66.5, thumb_mcp: 0.0, thumb_ip: 59.27}}
expected_contacts:
  - {vf: 1, links: [palm], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
  - {vf: 3, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1, min_digits: 1}
notes: >-
  Adducted-thumb wrap of a 35 mm cylinder: palm and wrapped fingers oppose (VF1 palm, VF2
  2-5); the adducted thumb (VF3) lies along the object and presses its side instead of
  wrapping around it. Ported from grasp_library/feix by `dexgrasp plan thumb` (the thumb's
  four actuators re-solved for this hand so its pad lands where the built-in thumb put it:
  worst keyframe pad error 7.1 mm, pad normal 44.6 deg, thumb penetration 0 mm; the fingers,
  palm pose and object kept). Approach cleared by `dexgrasp plan approach` (margin 1.6 mm,
  palm 0.5 mm; closest -4.1 mm before, +1.6 mm after): moved the grasp pose 12.2 mm back along
  the approach. `dexgrasp library check --spec` (protocol dexgrasp): PASS, drift 3.9 mm,
  rotation 8.7 deg, epsilon 0.198. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0,
  hand dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 5 screened rollouts): squeeze file deg,
  offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg, ring closed +16 deg
  further; full-protocol result PASS; 2 of 2 repeats with the palm shifted by N(0, 0.5 mm) per
  axis pass.
