# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #30 Palmar on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 30, name: Palmar, category: power, opposition: palm, virtual_fingers: "2-5", thumb: adducted}
object: prim_plate
hand_pose:            # the palm frame in the object frame
  position_mm: [60.0, -43.0, -21.5]
  rpy_deg: [-45.0, -90.0, -45.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 10, thumb_abd: -51.95, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 37.13}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 26, index_pip: 64, middle_mcp: 118.6, middle_pip: 89, ring_mcp: 65.1, ring_pip: 89, little_mcp: 38.7, little_pip: 89, thumb_abd: -51.95, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 37.13}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 66.0, index_pip: 89.02, middle_mcp: 120.0, middle_pip: 89.02, ring_mcp: 105.1, ring_pip: 89.02, little_mcp: 78.7, little_pip: 89.02, thumb_abd: -55.75, thumb_cmc: 0.0, thumb_mcp: 50.43, thumb_ip: 65.71}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Palmar: a flat plate pressed against the palm by the fingers curled over its distal edge,
  the plate shifted ulnarly so that the adducted thumb (at rest) stays beside its radial edge.
  The resting thumb lies in the index finger's flexion path, so the index stops on the thumb:
  to be tuned (e.g. thumb slightly abducted). Ported from grasp_library/feix by `dexgrasp plan
  thumb` (the thumb's four actuators re-solved for this hand so its pad lands where the
  built-in thumb put it: worst keyframe pad error 10.4 mm, pad normal 30 deg, thumb
  penetration 0 mm; the fingers, palm pose and object kept). `dexgrasp library check --spec`
  (protocol dexgrasp): FAIL: VF1: 0 of ['palm', 'thumb_metacarpal', 'thumb_proximal',
  'thumb_distal'] touch the object (none; digits none), need 1 link(s) on 1 digit(s); VF2: 0
  of ['index_proximal', 'index_middle', 'index_distal', 'middle_proximal', 'middle_middle',
  'middle_distal' ...
