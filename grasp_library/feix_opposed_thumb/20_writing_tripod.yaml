# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #20 Writing Tripod on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# re-planned by `dexgrasp plan pad --spec ... --with-digit index` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 20, name: Writing Tripod, category: precision, opposition: side, virtual_fingers: "3", thumb: abducted}
object: prim_rod_pen
hand_pose:            # the palm frame in the object frame
  position_mm: [-92.61, -84.81, -56.96]
  rpy_deg: [-49.7, 2.2, -18.3]
approach:
  offset_mm: [0.0, 0.0, -40.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85, thumb_abd: 8.63, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: 36.97, index_mcp: 0.0, index_pip: 17.12, middle_abd: -12.61, middle_mcp: 0.0, middle_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 8.63, thumb_cmc: 38.76, thumb_mcp: 20.92, thumb_ip: 10.69, index_abd: 36.97, index_mcp: 19.81, index_pip: 72.48, middle_abd: -12.61, middle_mcp: 26.16, middle_pip: 33.29}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 8.63, thumb_cmc: 43.76, thumb_mcp: 25.92, thumb_ip: 15.69, index_abd: 36.97, index_mcp: 24.81, index_pip: 77.48, middle_abd: -12.61, middle_mcp: 31.16, middle_pip: 38.29}}
expected_contacts:
  - {vf: 1, links: [thumb_distal, thumb_proximal], min: 1}
  - {vf: 2, links: [middle_middle, middle_distal], min: 1, min_digits: 1}
notes: >-
  Feix #20 Writing Tripod: pad grasp planned by `dexgrasp plan pad` (seed 1, --with-digit index;
  kinematic, python-fcl): pads {'thumb': 4.34, 'index': 3.49, 'middle': 4.27} mm from the
  object's surface (target 1), pad normals {'thumb': 64.4, 'index': 79.3, 'middle': 53.9} deg
  off the direction to it, worst penetration 1.68 mm, opposition gap 0.259; pregrasp opened 45
  deg, approach offset [0.0, 0.0, -40.0] mm (least sweep clearance 0.5 mm), squeeze 12 deg past
  the grasp. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, hand
  dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 3 screened rollouts): squeeze file deg, offset
  (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg, squeeze 5 deg past where thumb_cmc,
  thumb_mcp, thumb_ip, index_mcp, index_pip, middle_mcp, middle_pip stalled; full-protocol
  result PASS. The index is not in the taxonomy's VFs for this type (VF1 thumb, VF2 middle), so
  `--with-digit index` planned it onto the pen as the supporting digit on top. `library check
  --spec`: PASS, drift 0.76 mm, rotation 14.5 deg (the limit is 15), epsilon 0.024; after
  release the thumb pad (10.3 N), the index fingertip (5.9 N) and the middle finger's middle
  phalanx (4.1 N) hold the pen, as in the human writing tripod. Fragile: with the palm moved 1
  mm along palm +x, -x, +y, -y it passes 2 of 4 (-x and -y lose the pen). Re-tuned for the
  hand's true contact geometry (2026-12-21): `dexgrasp plan tune --protocol exact --spec ...
  --budget 6` (squeeze 5 deg past where thumb_cmc, thumb_mcp, thumb_ip, index_mcp, middle_mcp
  and middle_pip stalled in the file before), which let the pen go under `exact`; `library check
  --spec`: PASS under `dexgrasp` (drift 1.9 mm, rotation 6.8 deg, weakest contact 7.0 N) and
  `exact` (1.5 mm, 10.4 deg, 6.2 N).
