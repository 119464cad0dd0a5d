# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #18 Extension Type on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 18, name: Extension Type, category: power, opposition: pad, virtual_fingers: "2-4", thumb: abducted}
object: prim_plate
hand_pose:            # the palm frame in the object frame
  position_mm: [-6.1, -175.96, -55.24]
  rpy_deg: [-45.0, -90.0, -45.0]
approach:
  offset_mm: [0.0, 0.0, -40.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 49.7, thumb_cmc: 11.54, thumb_mcp: 2.86, thumb_ip: 0.0, index_abd: 18.44, index_mcp: 14.43, index_pip: 0.0, middle_abd: -30.19, middle_mcp: 17.38, middle_pip: 0.0, ring_abd: 50.0, ring_mcp: 21.55, ring_pip: 0.0, little_abd: 0.0, little_mcp: 120.0, little_pip: 89.02}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 49.7, thumb_cmc: 36.54, thumb_mcp: 27.86, thumb_ip: 6.04, index_abd: 18.44, index_mcp: 39.43, index_pip: 0.0, middle_abd: -30.19, middle_mcp: 42.38, middle_pip: 1.44, ring_abd: 50.0, ring_mcp: 46.55, ring_pip: 0.0, little_abd: 0.0, little_mcp: 120.0, little_pip: 89.02}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 49.7, thumb_cmc: 48.54, thumb_mcp: 39.86, thumb_ip: 18.04, index_abd: 18.44, index_mcp: 51.43, index_pip: 12.0, middle_abd: -30.19, middle_mcp: 54.38, middle_pip: 13.44, ring_abd: 50.0, ring_mcp: 58.55, ring_pip: 12.0, little_abd: 0.0, little_mcp: 120.0, little_pip: 89.02}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_middle, index_distal, middle_middle, middle_distal, ring_middle, ring_distal], min: 3, min_digits: 3}
notes: >-
  Feix #18 Extension Type: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python-fcl): pads {'thumb': 1.0, 'index': 1.03, 'middle': 1.02, 'ring': 1.03} mm from the
  object's surface (target 1), pad normals {'thumb': 18.7, 'index': 28.1, 'middle': 30.2,
  'ring': 28.1} deg off the direction to it, worst penetration 0 mm, opposition gap 0.022, the
  other fingers curled; pregrasp opened 25 deg, approach offset [0, 0, -40] mm (least sweep
  clearance 4.0 mm), squeeze 12 deg past the grasp.
