# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #12 Precision Disk on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# re-planned on the 70 mm disc by `dexgrasp plan pad --spec ...`, its thumb squeeze then edited by hand;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 12, name: Precision Disk, category: precision, opposition: pad, virtual_fingers: "2-5", thumb: abducted}
object: prim_disc_70
hand_pose:            # the palm frame in the object frame
  position_mm: [152.9, 13.13, -52.98]
  rpy_deg: [0.0, -90.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 50.46, thumb_cmc: 16.15, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -19.53, index_mcp: 3.46, index_pip: 0.0, middle_abd: -16.95, middle_mcp: 6.54, middle_pip: 0.0, ring_abd: 12.79, ring_mcp: 6.3, ring_pip: 0.0, little_abd: 24.38, little_mcp: 10.22, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 50.46, thumb_cmc: 41.15, thumb_mcp: 17.17, thumb_ip: 11.63, index_abd: -21.61, index_mcp: 28.46, index_pip: 5.86, middle_abd: -16.95, middle_mcp: 31.54, middle_pip: 2.7, ring_abd: 10.64, ring_mcp: 31.3, ring_pip: 2.49, little_abd: 24.38, little_mcp: 35.22, little_pip: 0.2}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 50.46, thumb_cmc: 47.15, thumb_mcp: 23.17, thumb_ip: 17.63, index_abd: -21.61, index_mcp: 40.46, index_pip: 17.86, middle_abd: -16.95, middle_mcp: 43.54, middle_pip: 14.7, ring_abd: 10.64, ring_mcp: 43.3, ring_pip: 14.49, little_abd: 24.38, little_mcp: 47.22, little_pip: 12.2}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal, ring_distal, little_distal], min: 4, min_digits: 4}
notes: >-
  Feix #12 Precision Disk: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python-fcl): pads {'thumb': 1.0, 'index': 1.01, 'middle': 1.01, 'ring': 1.0, 'little': 0.99}
  mm from the object's surface (target 1), pad normals {'thumb': 18.6, 'index': 30.5,
  'middle': 26.5, 'ring': 27.5, 'little': 24.2} deg off the direction to it, worst penetration
  0 mm, opposition gap 0, the other fingers curled; pregrasp opened 25 deg, approach offset
  [-40.0, 0.0, 0.0] mm (least sweep clearance 4.6 mm), squeeze 12 deg past the grasp. The
  object is the 70 mm disc, not the built-in library's 40 mm disc: on the 40 mm one four
  fingertips 19 mm apart do not reach its rim (the little stopped 15 mm off it, at the limit
  of its MCP). Planned afresh on the 70 mm disc by `dexgrasp plan pad --seed 0`, then edited
  by hand (2026-12-18): the thumb's squeeze 6 deg past the grasp instead of 12 (thumb_cmc,
  thumb_mcp, thumb_ip), since at 12 deg the thumb pushed the disc 14.6 mm into the fingers
  when the fixture let go and the middle finger then held it with its middle phalanx. `library
  check --spec`: PASS, drift 2.0 mm, rotation 3.7 deg, epsilon 0.19, weakest fingertip (index)
  0.21 N, release shift 15.9 mm (the disc still slides towards the palm when the fixture lets
  go). Fragile: thumb squeezes of 4 and 8 deg fail, and with the palm moved 1 mm along palm
  +x, -x, +y, -y it passes 1 of 4; every one of those holds the disc in all six directions but
  presses it with a middle phalanx instead of a fingertip. Pregrasp cleared by `dexgrasp plan
  pregrasp` (clearance 0.5 mm; the first keyframe put middle_distal-ring_distal,
  index_distal-middle_distal, index_middle-middle_middle, middle_middle-ring_middle into each
  other, deepest 0.79 mm): index_abd -21.61 -> -19.53, ring_abd 10.64 -> 12.79 deg.
