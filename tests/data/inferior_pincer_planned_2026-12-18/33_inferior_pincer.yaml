# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #33 Inferior Pincer on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 33, name: Inferior Pincer, category: precision, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: prim_sphere_20
hand_pose:            # the palm frame in the object frame
  position_mm: [-9.15, -12.63, -152.81]
  rpy_deg: [6.2, -40.4, -99.6]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 35.92, thumb_cmc: 1.33, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -60.0, index_mcp: 94.9, index_pip: 0.0, middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 35.92, thumb_cmc: 26.33, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -60.0, index_mcp: 119.9, index_pip: 0.0, middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 35.92, thumb_cmc: 38.33, thumb_mcp: 12.0, thumb_ip: 12.0, index_abd: -60.0, index_mcp: 120.0, index_pip: 12.0, middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal], min: 1, min_digits: 1}
notes: >-
  Feix #33 Inferior Pincer: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python-fcl): pads {'thumb': 1.0, 'index': 1.0} mm from the object's surface (target 1), pad
  normals {'thumb': 11.8, 'index': 11.3} deg off the direction to it, worst penetration 0 mm,
  opposition gap 0.003, the other fingers open; pregrasp opened 25 deg, approach offset
  [-40.0, 0.0, 0.0] mm (least sweep clearance 3.5 mm), squeeze 12 deg past the grasp.
