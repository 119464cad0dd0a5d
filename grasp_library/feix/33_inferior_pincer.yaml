# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #33 Inferior Pincer: pad grasp planned by `dexgrasp plan pad` on a 20 mm sphere,
# approach cleared by `dexgrasp plan approach --retreat`. Frames and units: grasp_library/README.md.
feix: {id: 33, name: Inferior Pincer, category: precision, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: prim_sphere_20
hand_pose:            # the palm frame in the object frame
  position_mm: [-17.67, -56.7, -123.02]
  rpy_deg: [6.2, -40.4, -99.6]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 23.21, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -4.78, index_mcp: 0.0, index_pip: 26.53, middle_abd: 0.0, middle_mcp: 28.24, middle_pip: 20.95, ring_abd: 0.0, ring_mcp: 120.0, ring_pip: 89.02, little_abd: 0.0, little_mcp: 120.0, little_pip: 89.02}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 23.21, thumb_cmc: 0.1, thumb_mcp: 0.55, thumb_ip: 0.0, index_abd: -25.75, index_mcp: 0.0, index_pip: 63.48, middle_abd: 0.0, middle_mcp: 120.0, middle_pip: 89.02, ring_abd: 0.0, ring_mcp: 120.0, ring_pip: 89.02, little_abd: 0.0, little_mcp: 120.0, little_pip: 89.02}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 23.21, thumb_cmc: 5.1, thumb_mcp: 5.55, thumb_ip: 5.0, index_abd: -25.75, index_mcp: 5.0, index_pip: 68.48, middle_abd: 0.0, middle_mcp: 120.0, middle_pip: 89.02, ring_abd: 0.0, ring_mcp: 120.0, ring_pip: 89.02, little_abd: 0.0, little_mcp: 120.0, little_pip: 89.02}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal], min: 1, min_digits: 1}
notes: >-
  Feix #33 Inferior Pincer: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python- fcl): pads {'thumb': 0.99, 'index': 0.99} mm from the object's surface (target 1),
  pad normals {'thumb': 12.2, 'index': 24.5} deg off the direction to it, worst penetration
  0.26 mm, opposition gap 0.273, the other fingers curled; pregrasp opened 25 deg, approach
  offset [-40, 0, 0] mm (least sweep clearance -0.4 mm), squeeze 12 deg past the grasp.
  Approach cleared by `dexgrasp plan approach` (margin 1.6 mm, palm 0.5 mm; closest -0.8 mm
  before, +1.6 mm after): opened the pregrasp middle x0.24; moved the grasp pose 1.0 mm back
  along the approach. The object is the 20 mm sphere (was the 6 mm bead, which the thumb and
  index tips met around and let slip; the opposed-thumb library uses the same sphere).
  `dexgrasp library check` (protocol dexgrasp): PASS, drift 7.5 mm, rotation 14.9 deg (the
  limit is 15), epsilon 0.20, weakest contact 7.8 N (thumb_distal), release shift 6.2 mm. With
  the palm moved 1 mm along palm +x, -x, +y or -y (four `library check --spec` runs) it passes
  1 of 4 (the others turn the sphere 16-25 deg under the pushes: the built-in thumb's pad
  pushes across the index pad, and the sphere rolls): a pass by a thread. `plan settle` found
  no better staging (its round 1 lost the thumb's contact). Pregrasp cleared by `dexgrasp plan
  pregrasp` (clearance 0.5 mm; the first keyframe put index_distal-middle_middle,
  index_distal-middle_distal, index_proximal-middle_proximal, index_middle-middle_middle,
  index_middle-middle_proximal into each other, deepest 8.38 mm): index_abd -51.5 -> -9.56,
  index_pip 38.81 -> 26.53 deg. Re-tuned on 2026-12-21 with `--robust 2` (AVX-512 host), where
  the file before let the bead turn 17.5 deg under the +z push at its own pose (it passed
  neither shifted repeat of experiments/feix_robustness.yaml on the AVX2 host): the index's
  abduction halved (-51.5 -> -25.75 deg). It passes its own pose and 3 of its 4 palm shifts
  (the lost one: the bead turns 15.4-20.8 deg), so it is still fragile. Tuned by `dexgrasp
  plan tune` (protocol dexgrasp, seed 0, 3 screened rollouts): squeeze file deg, offset (0.0,
  0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg, squeeze 5 deg past where thumb_cmc,
  thumb_mcp, thumb_ip, index_mcp, index_pip stalled; full-protocol result PASS; 2 of 2 repeats
  with the palm shifted by N(0, 0.5 mm) per axis pass. That re-tune (2026-12-23, `plan tune
  --budget 8 --robust 2 --workers 2`) answers the file before it turning the sphere 15.2 deg
  under the -x push here (out/feix_s1): now 12.8 deg; with the hand moved 1 mm along the
  object's +-x, +-y, +-z (six `library check` runs) it passes 5 of 6 (the file before: 3 of 6),
  the sixth, as for the file before, failing because the approach presses the sphere (13 N).
