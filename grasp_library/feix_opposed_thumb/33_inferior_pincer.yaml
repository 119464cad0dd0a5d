# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #33 Inferior Pincer on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` (on a 20 mm sphere), `plan settle`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 33, name: Inferior Pincer, category: precision, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: prim_sphere_20
hand_pose:            # the palm frame in the object frame
  position_mm: [3.21, 17.47, -149.86]
  rpy_deg: [9.21, -30.39, -107.5]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 35.92, thumb_cmc: 1.33, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -27.99, index_mcp: 94.9, index_pip: 0.0, middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 35.92, thumb_cmc: 26.33, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -60.0, index_mcp: 119.9, index_pip: 0.0, middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 35.92, thumb_cmc: 38.33, thumb_mcp: 12.0, thumb_ip: 12.0, index_abd: -60.0, index_mcp: 120.0, index_pip: 12.0, middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal], min: 1, min_digits: 1}
notes: >-
  Feix #33 Inferior Pincer: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python- fcl): pads {'thumb': 1.0, 'index': 1.0} mm from the object's surface (target 1), pad
  normals {'thumb': 11.8, 'index': 11.3} deg off the direction to it, worst penetration 0 mm,
  opposition gap 0.003, the other fingers open; pregrasp opened 25 deg, approach offset
  [-40.0, 0.0, 0.0] mm (least sweep clearance 3.5 mm), squeeze 12 deg past the grasp.
  Re-staged by `dexgrasp plan settle` (protocol dexgrasp, round 2): the hand pose moved 32.7
  mm and turned 12.0 deg to where the grasp settled; release shift 7.358 mm before, 0.398 mm
  after. The object is the 20 mm sphere, as in the built-in library since the same day; it was
  the 6 mm bead, which the pads lost (`plan pad`, then `plan tune --spec`). The same pad
  planner on the same sphere gives #24 Tip Pinch the same pinch (index straight, MCP 120 deg
  crank), which passes too, but that is this type's pad- to-pad shape and not the tip pinch's
  curled index, so #24 is left failing on the bead. `dexgrasp library check --spec` (protocol
  dexgrasp): PASS, drift 3.1 mm. With the palm moved 1 mm along palm +x, -x, +y or -y (four
  `library check --spec` runs) it passes 3 of 4 (-y turns the sphere 18 deg). Pregrasp cleared
  by `dexgrasp plan pregrasp` (clearance 0.5 mm; the first keyframe put
  index_proximal-middle_proximal into each other, deepest 0.61 mm): index_abd -60 -> -27.99
  deg.
