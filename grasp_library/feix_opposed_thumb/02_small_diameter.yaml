# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #2 Small Diameter on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 2, name: Small Diameter, category: power, opposition: palm, virtual_fingers: "2-5", thumb: abducted}
object: prim_cylinder_small
hand_pose:            # the palm frame in the object frame
  position_mm: [-32.6, -84.6, -0.8]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 10, thumb_abd: -56.94, thumb_cmc: 95.0, thumb_mcp: 0.0, thumb_ip: 44.79}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 120, index_pip: 87.52, middle_mcp: 120, middle_pip: 87.52, ring_mcp: 89.17, ring_pip: 89, little_mcp: 58.92, little_pip: 87.12, thumb_abd: -59.06, thumb_cmc: 53.92, thumb_mcp: 76.62, thumb_ip: 53.44}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: -34.06, thumb_cmc: 28.92, thumb_mcp: 100.0, thumb_ip: 28.44, index_mcp: 120.0, index_pip: 89.02, middle_mcp: 120.0, middle_pip: 89.02, ring_mcp: 114.17, ring_pip: 89.02, little_mcp: 83.92, little_pip: 89.02}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Power wrap of a 25 mm cylinder across the top of the palm near the finger bases: the fingers
  close into a fist around it (this hand's fist closes just distal of the palm, so the palm
  contact is marginal). The abducted thumb should close over the cylinder or the index and
  middle middle phalanges; the search did not find a thumb contact, to be tuned. Ported from
  grasp_library/feix by `dexgrasp plan thumb` (the thumb's four actuators re-solved for this
  hand so its pad lands where the built-in thumb put it: worst keyframe pad error 31 mm, pad
  normal 45.3 deg, thumb penetration 0.9 mm; the fingers, palm pose and object kept).
  `dexgrasp library check --spec` (protocol dexgrasp): PASS, drift 1.9 mm, rotation 5.6 deg,
  epsilon 0.314. Pregrasp cleared by `dexgrasp plan pregrasp` (clearance 0.5 mm; the first
  keyframe put palm-thumb_proximal into each other, deepest 3.98 mm): thumb_abd -48 -> -56.94
  deg. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, hand
  dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 5 screened rollouts): squeeze 25 deg, offset
  (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg; full-protocol result PASS; 2 of 2
  repeats with the palm shifted by N(0, 0.5 mm) per axis pass.
  Re-tuned on 2026-12-21 with `--robust 2` on an AVX-512 host, where the file before (squeeze
  10 deg past the stall) lost the index at its own pose; the same squeeze-25 candidate had been
  found on the AVX2 host that morning. On both hosts it passes its own pose and the second of
  the two palm-shifted repeats of experiments/feix_robustness_opposed_thumb.yaml and loses the
  first (a VF2 finger off): fragile, 3 of its 4 palm shifts pass.
