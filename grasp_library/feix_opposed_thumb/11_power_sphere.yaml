# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #11 Power Sphere on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# planned by `dexgrasp plan wrap --spec` and tuned by `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 11, name: Power Sphere, category: power, opposition: palm, virtual_fingers: "2-5", thumb: abducted}
object: prim_sphere_70
hand_pose:            # the palm frame in the object frame
  position_mm: [-52.52, 0.5, -78.5]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_abd: 25, index_mcp: 10.0, middle_abd: 8, middle_mcp: 10.0, ring_abd: 8, ring_mcp: 10.0, little_abd: 25, little_mcp: 10.0, thumb_abd: 60.0, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 0.0, index_pip: 0.0, middle_pip: 0.0, ring_pip: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 73.26, index_pip: 64.86, middle_mcp: 53.18, middle_pip: 61.48, ring_mcp: 49.1, ring_pip: 55.54, little_mcp: 64.01, little_pip: 55.53, thumb_abd: 60.0, thumb_cmc: 9.08, thumb_mcp: 24.38, thumb_ip: 75.18}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 83.26, index_pip: 74.86, middle_mcp: 63.18, middle_pip: 71.48, ring_mcp: 59.1, ring_pip: 65.54, little_mcp: 74.01, little_pip: 65.53, thumb_abd: 60.0, thumb_cmc: 19.08, thumb_mcp: 34.38, thumb_ip: 80.0}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 2}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Feix #11 Power Sphere: wrap grasp planned by `dexgrasp plan wrap` (kinematic auto-grasp,
  python-fcl): palm moved [0.0, -12.0, -6.0] mm in its frame and onto the object, thumb_abd 60
  deg; 2 of 2 contact groups met by index_distal, little_distal, middle_distal, palm,
  ring_distal, thumb_metacarpal, thumb_proximal; epsilon 0.4363 (L1, mu 0.8); worst
  penetration 0.108 mm; approach clearance 0.52 mm (candidate 1 of 118 by score); squeeze 10
  deg past contact. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, hand
  dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 2 screened rollouts): squeeze file deg,
  offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg, squeeze 10 deg past where
  thumb_cmc, thumb_mcp, thumb_ip, index_mcp, index_pip, middle_mcp, middle_pip, ring_mcp,
  ring_pip, little_mcp, little_pip stalled; full-protocol result PASS.
