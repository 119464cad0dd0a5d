# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #25 Lateral Tripod on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# re-planned by `dexgrasp plan pad --spec ... --with-digit index` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 25, name: Lateral Tripod, category: intermediate, opposition: side, virtual_fingers: "3", thumb: abducted}
object: prim_rod_pen
hand_pose:            # the palm frame in the object frame
  position_mm: [-109.75, -71.77, -59.77]
  rpy_deg: [-49.7, 2.2, -18.3]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 54.97, thumb_cmc: 6.73, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: 57.9, index_mcp: 92.18, index_pip: 1.41, middle_abd: -18.23, middle_mcp: 60.6, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 54.97, thumb_cmc: 39.46, thumb_mcp: 36.46, thumb_ip: 28.34, index_abd: 57.9, index_mcp: 118.11, index_pip: 24.69, middle_abd: -22.83, middle_mcp: 90.18, middle_pip: 33.91, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 54.97, thumb_cmc: 49.46, thumb_mcp: 46.46, thumb_ip: 38.34, index_abd: 57.9, index_mcp: 120.0, index_pip: 34.69, middle_abd: -22.83, middle_mcp: 100.18, middle_pip: 43.91, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
expected_contacts:
  - {vf: 1, links: [thumb_distal, thumb_proximal], min: 1}
  - {vf: 2, links: [middle_middle, middle_distal], min: 1, min_digits: 1}
notes: >-
  Feix #25 Lateral Tripod: pad grasp planned by `dexgrasp plan pad` (seed 2, --with-digit
  index; kinematic, python-fcl): pads {'thumb': 1.21, 'index': 1.08, 'middle': 1.45} mm from
  the object's surface (target 1), pad normals {'thumb': 38.8, 'index': 23.3, 'middle': 44.3}
  deg off the direction to it, worst penetration 2.53 mm, opposition gap 0.324, the other
  fingers open; pregrasp opened 25 deg, approach offset [-40, 0, 0] mm (least sweep clearance
  3.0 mm), squeeze 12 deg past the grasp. Tuned by `dexgrasp plan tune` (protocol dexgrasp,
  seed 0, hand dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 5 screened rollouts): squeeze
  file deg, offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg, middle+thumb
  closed +16 deg further, squeeze 10 deg past where thumb_cmc, thumb_mcp, thumb_ip, index_mcp,
  index_pip, middle_mcp, middle_pip stalled; full-protocol result PASS. The index is not in
  the taxonomy's VFs for this type, so `--with-digit index` planned it onto the pen too; after
  the tune it only grazes it (index_middle 0.33 N), and the thumb and middle fingertips hold
  the pen (4.3 and 4.2 N). `library check --spec`: PASS, drift 4.5 mm, rotation 7.3 deg,
  epsilon 0 (two main contacts resist no torque about the line between them). Fragile: with
  the palm moved 1 mm along palm +x, -x, +y, -y it passes 2 of 4 (+x and +y lose the pen).
  Seed 0 (same recipe, tuned to squeeze 20 deg) also passed, at rotation 14.98 deg and 0 of 4
  with the palm moved, so seed 2 was kept. Pregrasp cleared by `dexgrasp plan pregrasp`
  (clearance 0.5 mm; the first keyframe put none overlapping into each other, deepest -0.12
  mm): middle_abd -22.83 -> -18.23 deg.
