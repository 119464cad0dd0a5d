# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #26 Sphere 4 Finger on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` (on a 30 mm sphere) and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 26, name: Sphere 4 Finger, category: power, opposition: pad, virtual_fingers: "2-4", thumb: abducted}
object: prim_sphere_30
hand_pose:            # the palm frame in the object frame
  position_mm: [-86.6, -10.16, -119.57]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {little_abd: 0.0, little_mcp: 120.0, little_pip: 89.02, thumb_abd: 54.83, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -2.67, index_mcp: 72.86, index_pip: 0.0, middle_abd: -3.42, middle_mcp: 55.12, middle_pip: 0.0, ring_abd: -0.73, ring_mcp: 62.01, ring_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {little_abd: 0.0, little_mcp: 120.0, little_pip: 89.02, thumb_abd: 54.83, thumb_cmc: 14.48, thumb_mcp: 23.9, thumb_ip: 15.83, index_abd: -2.67, index_mcp: 98.62, index_pip: 15.35, middle_abd: -3.42, middle_mcp: 83.92, middle_pip: 15.68, ring_abd: -4.35, ring_mcp: 85.62, ring_pip: 20.97}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {little_abd: 0.0, little_mcp: 120.0, little_pip: 89.02, thumb_abd: 54.83, thumb_cmc: 24.48, thumb_mcp: 33.9, thumb_ip: 25.83, index_abd: -2.67, index_mcp: 108.62, index_pip: 25.35, middle_abd: -3.42, middle_mcp: 93.92, middle_pip: 25.68, ring_abd: -4.35, ring_mcp: 95.62, ring_pip: 30.97}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal], min: 3, min_digits: 3}
notes: >-
  Feix #26 Sphere 4 Finger: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python- fcl): pads {'thumb': 1.62, 'index': 3.98, 'middle': 0.54, 'ring': 4.23} mm from the
  object's surface (target 1), pad normals {'thumb': 43.6, 'index': 68.6, 'middle': 8.0,
  'ring': 91.8} deg off the direction to it, worst penetration 1.94 mm, opposition gap 0.031;
  pregrasp opened 45 deg, approach offset [-40.0, 0.0, 0.0] mm (least sweep clearance 1.0 mm),
  squeeze 12 deg past the grasp. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0,
  hand dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 2 screened rollouts): squeeze file deg,
  offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg, squeeze 10 deg past where
  thumb_cmc, thumb_mcp, thumb_ip, index_mcp, index_pip, middle_mcp, middle_pip, ring_mcp,
  ring_pip stalled; full-protocol result PASS. The object is the 30 mm sphere, not the
  built-in library's 70 mm one: on the 70 mm sphere (`plan pad` with seeds 0 and 1, `plan tune
  --spec`, `plan settle`) the index never touched and the sphere was lost, on the 40 mm one it
  was flung. `dexgrasp library check --spec` (protocol dexgrasp): PASS, drift 1.8 mm, rotation
  4.2 deg, epsilon 0.26, weakest contact 2.6 N (middle_distal), release shift 12.2 mm, the
  little finger curled out of the way (#27 Quadpod holds the same sphere with it open). With
  the palm moved 1 mm along palm +x, -x, +y or -y (four `library check --spec` runs) it passes
  4 of 4. `plan settle` staged it where it settled (release shift 0.3-1.2 mm) but then only 2
  of the 3 VF2 fingers touch, so it is kept as tuned. Pregrasp cleared by `dexgrasp plan
  pregrasp` (clearance 0.5 mm; the first keyframe put middle_middle-ring_middle,
  middle_middle-ring_distal, middle_distal-ring_distal into each other, deepest 0.96 mm):
  ring_abd -4.35 -> -0.73 deg.
