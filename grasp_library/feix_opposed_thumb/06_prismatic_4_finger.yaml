# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #6 Prismatic 4 Finger on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, then planned afresh by `plan pad --hold` and `plan squeeze --grip-n` (notes);
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 6, name: Prismatic 4 Finger, category: precision, opposition: pad, virtual_fingers: "2-5", thumb: abducted}
object: prim_cylinder_prismatic
hand_pose:            # the palm frame in the object frame
  position_mm: [-83.12, -123.03, 17.47]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 46.28, thumb_cmc: 5.94, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: 4.0, index_mcp: 86.24, index_pip: 0.0, middle_abd: 0.0, middle_mcp: 87.5, middle_pip: 0.0, ring_abd: 4.0, ring_mcp: 81.89, ring_pip: 0.0, little_abd: 8.0, little_mcp: 70.07, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 59.8, thumb_cmc: 30.14, thumb_mcp: 9.24, thumb_ip: 8.06, index_abd: 4.0, index_mcp: 91.94, index_pip: 13.25, middle_abd: 0.0, middle_mcp: 93.07, middle_pip: 12.77, ring_abd: 4.0, ring_mcp: 90.58, ring_pip: 8.1, little_abd: 8.0, little_mcp: 80.93, little_pip: 8.25}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 44.9, thumb_cmc: 29.33, thumb_mcp: 9.51, thumb_ip: 8.73, index_abd: 4.0, index_mcp: 99.69, index_pip: 13.08, middle_abd: 0.0, middle_mcp: 100.85, middle_pip: 12.6, ring_abd: 4.0, ring_mcp: 99.28, ring_pip: 7.15, little_abd: 8.0, little_mcp: 94.83, little_pip: 3.4}, torque_limits_nm: {thumb_cmc: 0.491, thumb_mcp: 0.276, thumb_ip: 0.103, index_mcp: 0.082, index_pip: 0.145, middle_mcp: 0.034, middle_pip: 0.059, ring_mcp: 0.036, ring_pip: 0.062, little_mcp: 0.037, little_pip: 0.056}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal, ring_distal, little_distal], min: 4, min_digits: 4}
notes: >-
  Feix #6 Prismatic 4 Finger: pad grasp planned by `dexgrasp plan pad` (seed 0, --hold
  index_abd=4, --hold middle_abd=0, --hold ring_abd=4, --hold little_abd=8; kinematic,
  python-fcl): pads {'thumb': 1.0, 'index': 1.0, 'middle': 1.0, 'ring': 1.0, 'little': 1.0} mm
  from the object's surface (target 1), pad normals {'thumb': 27.3, 'index': 13.7, 'middle':
  14.2, 'ring': 8.8, 'little': 17.3} deg off the direction to it, worst penetration 0 mm,
  opposition gap 0, the other fingers open; pregrasp opened 25 deg, approach offset [-40.0,
  0.0, 0.0] mm (least sweep clearance 3.3 mm), squeeze 12 deg past the grasp. Squeeze
  re-solved by `dexgrasp plan squeeze --depth-mm 4 --max-gap-mm 5 --grip-n 11 --min-share 0.5`
  (each contact point 4 mm along the object's inward normal past the grasp, least squares over
  the digit's actuators; the pushes balanced, normal forces summing to 11 N with 2.33 N and
  75.7 N mm left over, each held by torque limits): thumb (thumb_distal, gap 1.09 mm):
  thumb_abd -14.89, thumb_cmc -0.82, thumb_mcp +0.27, thumb_ip +0.67 deg, 4 mm along the
  normal, 5.04 N of at most 5.89 N (limits thumb_cmc 0.491, thumb_mcp 0.276, thumb_ip 0.103 N
  m); index (index_distal, gap 1.07 mm): index_mcp +7.75, index_pip -0.17 deg, 4 mm along the
  normal, 2.66 N of at most 8.45 N (limits index_mcp 0.082, index_pip 0.145 N m); middle
  (middle_distal, gap 1.09 mm): middle_mcp +7.78, middle_pip -0.17 deg, 4 mm along the normal,
  1.10 N of at most 8.48 N (limits middle_mcp 0.034, middle_pip 0.059 N m); ring (ring_distal,
  gap 1.09 mm): ring_mcp +8.7, ring_pip -0.95 deg, 4 mm along the normal, 1.10 N of at most
  7.98 N (limits ring_mcp 0.036, ring_pip 0.062 N m); little (little_distal, gap 1.08 mm):
  little_mcp +13.9, little_pip -4.85 deg, 4 mm along the normal, 1.10 N of at most 7.62 N
  (limits little_mcp 0.037, little_pip 0.056 N m).
