# How robust the 33 Feix postures of grasp_library/feix_opposed_thumb (the opposed-thumb
# variant) are to where the palm lands: each
# posture runs `trials` times, repeat 0 at its own pose and repeats 1.. with the palm shifted by
# seeded N(0, pose_noise_mm) along each palm axis (the shifts come from the run's seed, the
# same on every run). The `guarded` protocol stops the arm's approach on contact, as a real
# arm that missed its pose by a fraction of a millimetre would, so a palm shifted into the
# object it rests on is stopped by it instead of being driven through it (grasp_library/README.md,
# "Validation protocol"). The summary's `robustness` block counts the files passing at their
# own pose, the shifted repeats that pass, and the files that pass every repeat; the last is
# the figure that should carry from one machine to another (README: "On another machine the
# passes move").
experiment: grasp_set
name: feix_robustness_opposed_thumb
description: The 33 Feix postures on the opposed-thumb variant, nominal pose and two palm-shifted repeats (0.5 mm), guarded protocol
seed: 0
trials: 3
hand:
  spec: ../dexgrasp/hand/data/dexlink_opposed_thumb.yaml   # relative to this file
  supply_voltage: 12.0      # [V]
params:
  library: grasp_library/feix_opposed_thumb
  protocol: guarded
  pose_noise_mm: 0.5        # [mm] std per palm axis, repeats >= 1
  render: false
