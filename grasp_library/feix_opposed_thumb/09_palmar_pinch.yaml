# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #9 Palmar Pinch on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 9, name: Palmar Pinch, category: precision, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: coin_us_quarter
hand_pose:            # the palm frame in the object frame
  position_mm: [-38.88, -54.26, -138.02]
  rpy_deg: [-17.1, -53.6, -69.1]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 38.55, thumb_cmc: 0.48, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -27.4, index_mcp: 92.91, index_pip: 0.0, middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 38.55, thumb_cmc: 25.48, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -60.0, index_mcp: 117.91, index_pip: 0.0, middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 38.55, thumb_cmc: 37.48, thumb_mcp: 12.0, thumb_ip: 12.0, index_abd: -60.0, index_mcp: 120.0, index_pip: 12.0, middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal], min: 1, min_digits: 1}
notes: >-
  Feix #9 Palmar Pinch: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic, python-
  fcl): pads {'thumb': 1.0, 'index': 1.0} mm from the object's surface (target 1), pad normals
  {'thumb': 6.6, 'index': 6.5} deg off the direction to it, worst penetration 0 mm, opposition
  gap 0.065, the other fingers open; pregrasp opened 25 deg, approach offset [-40, 0, 0] mm
  (least sweep clearance 3.6 mm), squeeze 12 deg past the grasp. Pregrasp cleared by `dexgrasp
  plan pregrasp` (clearance 0.5 mm; the first keyframe put index_proximal-middle_proximal into
  each other, deepest 0.67 mm): index_abd -60 -> -27.4 deg.
