# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #22 Parallel Extension on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`, the squeeze then edited by hand;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 22, name: Parallel Extension, category: precision, opposition: pad, virtual_fingers: "2-5", thumb: adducted}
object: prim_plate
hand_pose:            # the palm frame in the object frame
  position_mm: [-13.26, -136.27, 65.12]
  rpy_deg: [-180.0, -30.0, 90.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 48.0, thumb_cmc: 13.82, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: 0.0, index_mcp: 83.33, index_pip: 0.0, middle_abd: 0.0, middle_mcp: 95.0, middle_pip: 0.0, ring_abd: -0.0, ring_mcp: 35.36, ring_pip: 7.43, little_abd: -0.0, little_mcp: 60.72, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 48.0, thumb_cmc: 34.6, thumb_mcp: 6.1, thumb_ip: 0.1, index_abd: 0.0, index_mcp: 91.05, index_pip: 17.52, middle_abd: 0.0, middle_mcp: 96.59, middle_pip: 14.3, ring_abd: -0.0, ring_mcp: 49.88, ring_pip: 42.72, little_abd: -0.0, little_mcp: 71.8, little_pip: 15.98}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 48.0, thumb_cmc: 39.6, thumb_mcp: 11.1, thumb_ip: 5.1, index_abd: 0.0, index_mcp: 96.05, index_pip: 22.52, middle_abd: 0.0, middle_mcp: 101.59, middle_pip: 19.3, ring_abd: -0.0, ring_mcp: 69.88, ring_pip: 47.72, little_abd: -0.0, little_mcp: 91.8, little_pip: 20.98}}
expected_contacts:
  - {vf: 1, links: [thumb_distal, thumb_proximal], min: 1}
  - {vf: 2, links: [index_middle, index_distal, middle_middle, middle_distal, ring_middle, ring_distal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Feix #22 Parallel Extension: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python-fcl): pads {'thumb': 1.37, 'index': 1.0, 'middle': 0.2, 'ring': 1.02, 'little': 1.0}
  mm from the object's surface (target 1), pad normals {'thumb': 31.8, 'index': 12.2,
  'middle': 1.1, 'ring': 37.1, 'little': 2.1} deg off the direction to it, worst penetration 0
  mm, opposition gap 0, the other fingers open; pregrasp opened 25 deg, approach offset [-40,
  0, 0] mm (least sweep clearance 1.1 mm), squeeze 12 deg past the grasp. Tuned by `dexgrasp
  plan tune` (protocol dexgrasp, seed 0, hand dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 8
  screened rollouts): squeeze file deg, offset (0.0, 0.0, 0.0) mm, finger abduction x1,
  thumb_abd +0 deg, squeeze 5 deg past where thumb_cmc, thumb_mcp, thumb_ip, index_mcp,
  index_pip, middle_mcp, middle_pip, ring_mcp, ring_pip, little_mcp, little_pip stalled;
  full-protocol result FAIL: VF2: 2 of ['index_middle', 'index_distal', 'middle_middle',
  'middle_distal', 'ring_middle', 'ring_distal', 'little_middle', 'little_distal'] touch the
  object (index_distal, middle_distal; digits index, middle), need 4 link(s) on 4 digit(s).
  Then edited by hand (2026-12-18): the squeeze closes ring_mcp and little_mcp 15 deg further
  (ring 54.88 -> 69.88, little 76.8 -> 91.8 deg). Four fingertips on a rigid plate are
  statically indeterminate: at the tuned squeeze the ring and little met it with 0.43 and 7.0
  N but lost it when the fixture let go. `library check --spec`: PASS, drift 3.2 mm, rotation
  2.4 deg, all four fingertips and the thumb pressing after release (0.34-8.1 N), release
  shift 6.4 mm; 10 deg further fails (the ring loses the plate), 20 deg passes; 4 of 4 with
  the palm moved 1 mm along palm +x, -x, +y, -y. `plan settle` (round 1, release shift 0.34
  mm) passed too but only 1 of 4 with the palm moved, so it was not kept.
