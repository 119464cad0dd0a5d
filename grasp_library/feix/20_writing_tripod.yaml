# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #20 Writing Tripod: planned by `dexgrasp plan pad --with-digit index` (the index on the
# pen as well), tuned in simulation by `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 20, name: Writing Tripod, category: precision, opposition: side, virtual_fingers: "3", thumb: abducted}
object: prim_rod_pen
hand_pose:            # the palm frame in the object frame
  position_mm: [-83.76, -67.72, -59.13]
  rpy_deg: [-49.7, 2.2, -18.3]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85, thumb_abd: 42.62, thumb_cmc: 6.36, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: 51.86, index_mcp: 33.09, index_pip: 18.89, middle_abd: -42.32, middle_mcp: 3.48, middle_pip: 6.35}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 42.62, thumb_cmc: 6.93, thumb_mcp: 17.59, thumb_ip: 9.64, index_abd: 51.86, index_mcp: 78.09, index_pip: 63.89, middle_abd: -42.32, middle_mcp: 48.48, middle_pip: 51.35}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_mcp: 17.59, thumb_ip: 9.64, index_mcp: 98.09, index_pip: 83.89, middle_mcp: 68.48, middle_pip: 71.35}}
expected_contacts:
  - {vf: 1, links: [thumb_distal, thumb_proximal], min: 1}
  - {vf: 2, links: [middle_middle, middle_distal], min: 1, min_digits: 1}
notes: >-
  Feix #20 Writing Tripod: pad grasp planned by `dexgrasp plan pad` (seed 1, --with-digit
  index; kinematic, python-fcl): pads {'thumb': 2.72, 'index': 2.54, 'middle': 3.01} mm from
  the object's surface (target 1), pad normals {'thumb': 47.5, 'index': 26.6, 'middle': 45.7}
  deg off the direction to it, worst penetration 2.11 mm, opposition gap 0.452; pregrasp
  opened 45 deg, approach offset [-40, 0, 0] mm (least sweep clearance 2.9 mm), squeeze 12 deg
  past the grasp. The index is not in the taxonomy's VFs for this type (VF1 thumb, VF2
  middle), so `--with-digit index` planned it onto the pen as the supporting digit on top.
  `library check` (2026-12-18): PASS, drift 1.5 mm, rotation 7.5 deg, epsilon 0.076; after
  release the index fingertip (20.4 N), the side of the thumb's proximal phalanx (12.8 N, not
  its pad: this thumb cannot face the pen with its pad), the middle fingertip (2.7 N) and the
  ring's middle phalanx (9.2 N) hold the pen. Fragile: with the palm moved 1 mm along palm +x,
  -x, +y, -y it passes 1 of 4 (-x and -y put the thumb's metacarpal on the pen instead, +y
  loses the middle finger's contact). Pregrasp cleared by `dexgrasp plan pregrasp` (clearance
  0.5 mm; the first keyframe put thumb_distal-index_proximal, thumb_distal-index_middle into
  each other, deepest 9.72 mm): thumb_cmc 0 -> 6.36 deg. Tuned by `dexgrasp plan tune`
  (protocol dexgrasp, seed 1, 8 screened rollouts): squeeze 20 deg, offset (0.0, 0.0, 0.0) mm,
  finger abduction x1, thumb_abd +0 deg, thumb held at its grasp target; full-protocol result
  PASS.
