# DexLink Hand, opposed-thumb variant: the built-in model (dexlink.yaml) with the thumb's CMC
# mount and abduction axis from the opposition design search (`dexgrasp design thumb-mount`);
# every other number is the built-in one. Use it with `dexgrasp hand --spec FILE ...`.
# The grasp library is written for the built-in thumb; postures for this one need re-planning
# (`dexgrasp plan thumb`; grasp_library/JOURNAL.md, "Another hand"). grasp_library/feix_opposed_thumb holds the
# 33 Feix types re-planned for it (experiments/feix_opposed_thumb.yaml).
#
#
# Units: lengths in millimetres (*_mm), angles in degrees (*_deg), masses in grams (*_g),
# prices in US dollars (*_usd). The loader converts to SI (m, rad, kg) inside.
#
# Frames (all right-handed):
#   palm frame   origin at the centre of the palm's wrist face; +z distal (towards the fingertips),
#                +x palmar (out of the palm), +y radial (towards the thumb). Right hand.
#   finger base  one per digit, at the MCP centre (thumb: the CMC centre), given by `mount`
#                (xyz_mm in the palm frame, rpy_deg = fixed-axis roll-pitch-yaw, URDF order);
#                +z along the digit in the open pose, +x the direction flexion moves it,
#                +y = z cross x.
#   link frames  origin on the link's proximal joint axis, axes as the finger base at zero.
# Quaternions, where dexgrasp prints them, are (x, y, z, w) as in PyBullet.
#
# Provenance keys: every block with numbers has `source:`, or `sources:` naming each field.
# Tags: [paper] the DexLink paper (../shared/paper/dexlink_hand.tex), [anthro] published
# anthropometry, [datasheet] shared/reference/actuators.md, [derived] a named computation,
# [design] a design choice of this model (reason given), [estimate] engineering estimate.

name: DexLink
version: 1

anthropometry:
  hand_length_mm: 190.0
  source: "[paper] Sec. Hand Mechanism: 190 mm length; used as hand length HL for Buchholz ratios"

palm:
  length_mm: 92.0          # wrist face to the middle finger's MCP axis
  width_mm: 76.0           # four 17 mm fingers on a 19 mm pitch, plus 2 mm walls
  thickness_mm: 38.0
  dorsal_offset_mm: 2.0    # the palm box spans x in [-thickness/2 - offset, thickness/2 - offset]
  corner_radius_mm: 6.0
  sources:
    length_mm: "[derived] hand length 190 mm minus the finger length (proximal+middle+distal = 98.4 mm), rounded"
    width_mm: "[derived] 4 x 17 mm finger width [paper Fig. 2a] + 3 x 2 mm gaps + 2 x 2 mm walls"
    thickness_mm: "[design] houses the KST X06 servos (20 x 7 x 16.6 mm [datasheet]) and N20 motors (12 x 10 mm) side by side; with the thumb this gives the paper's 55 mm depth"
    dorsal_offset_mm: "[design] motor housings sit dorsal of the finger axes"
    corner_radius_mm: "[design] rounded 3D-printed shell"

finger:                    # the four fingers are identical [paper Sec. Four-finger Mechanism]
  proximal_mm: 50.4
  middle_mm: 27.2
  distal_mm: 20.8
  width_mm: 17.0
  thickness_mm: 16.0
  pad_depth_mm: 7.0        # the tip frame sits this far proximal of the distal end, on the pad
  sources:
    proximal_mm: "[anthro] Buchholz, Armstrong & Goldstein, Ergonomics 35(3) 1992, index proximal 0.265 HL"
    middle_mm: "[anthro] Buchholz et al. 1992, index middle 0.143 HL"
    distal_mm: "[anthro] Buchholz et al. 1992, index distal 0.097 HL = 18.4 mm, + 2.4 mm printed tip cap (nail region)"
    width_mm: "[paper] Fig. 2a caption: finger width of 17 mm"
    thickness_mm: "[design] fits the N20 gearmotor (10 x 12 mm) inside the proximal phalanx [paper: PIP motor in the proximal phalanx]"
    pad_depth_mm: "[design] centre of the fingertip pad, about one pad radius from the tip"

# Finger placement: "strategically positioned at varying heights on the palm" [paper]. Heights
# (z) follow the metacarpal length differences of Buchholz et al. 1992 (index 0.374, middle 0.373,
# ring 0.336, little 0.295 HL): 0, 0, -7, -15 mm relative to the middle finger.
mounts:
  index:  {xyz_mm: [0.0, 28.5, 92.0], rpy_deg: [0.0, 0.0, 0.0]}
  middle: {xyz_mm: [0.0, 9.5, 92.0], rpy_deg: [0.0, 0.0, 0.0]}
  ring:   {xyz_mm: [0.0, -9.5, 85.0], rpy_deg: [0.0, 0.0, 0.0]}
  little: {xyz_mm: [0.0, -28.5, 77.0], rpy_deg: [0.0, 0.0, 0.0]}
  thumb:  {xyz_mm: [27.00, 28.20, 33.50], rpy_deg: [-27.132, -36.712, -110.366]}
  source: "[derived] fingers: x = 0: the MCP axes on the palm's mid-plane; y: 19 mm finger pitch (17 mm width + 2 mm gap), centred on the palm; z: Buchholz et al. 1992 metacarpal length differences (above) from the 92 mm palm. Thumb [derived]: `dexgrasp design thumb-mount --seed 4` (differential evolution, 12 generations: CMC at (28.6, 28.2, 33.5) mm, adducted rest pose along the index side, abduction axis fixed in the palm, maximising the pad-to-pad pinch margin against the friction cone, see dexgrasp/design/thumb_mount.py), then the CMC moved 1.6 mm dorsally (x 28.6 -> 27.0 mm) so that the flat hand is 56.5 mm deep like the built-in one (paper 55 mm)"

thumb:
  metacarpal_mm: 47.7
  proximal_mm: 37.2
  distal_mm: 30.0
  width_mm: 17.0
  thickness_mm: 16.0
  pad_depth_mm: 8.0
  cmc_abd_axis: [-0.69062, -0.49833, -0.52413]   # in the thumb base frame; flexion axes are +y of each link
  sources:
    metacarpal_mm: "[anthro] Buchholz et al. 1992, thumb metacarpal 0.251 HL"
    proximal_mm: "[anthro] Buchholz et al. 1992, thumb proximal 0.196 HL"
    distal_mm: "[anthro] Buchholz et al. 1992, thumb distal 0.158 HL"
    width_mm: "[paper] same phalanx section as the fingers (17 mm)"
    thickness_mm: "[design] same as the fingers"
    pad_depth_mm: "[design] centre of the thumb pad"
    cmc_abd_axis: "[derived] dexgrasp design thumb-mount --seed 4 (see mounts.source): the axis (-0.497, 0.623, -0.605) in the palm frame (polar 127.2 deg from +z, azimuth 128.6 deg from +x), oblique like the human CMC's, so abduction swings the thumb from lying along the index side (servo at -60 deg) out in front of the palm with its pad turned towards the finger pads (servo at +60 deg)"

# ---- mechanisms ------------------------------------------------------------------------
# Crossed four-bar, PIP+DIP (paper Eqs. 1-7). Produced by `dexgrasp design fit-linkage --seed 7`.
crossed_fourbar:
  l_m_mm: 45.0
  l_p_mm: 21.657
  l_d_mm: 45.0
  l_j_mm: 50.4
  theta_m0_deg: -41.571
  stroke_deg: 89.02
  branch: -1
  source: "[derived] dexgrasp design fit-linkage --seed 7 (differential evolution to the linear PIP-DIP synergy of Rijpkema & Girard 1991 with the paper's 90/50 deg ranges; l_j = proximal phalanx length as the paper states)"

# Spherical four-bar, MCP flexion (paper Eqs. 8-13 with the sign convention resolved; see
# dexgrasp/kinematics/spherical_fourbar.py). The crank axis lies 8 deg off the palm normal.
spherical_fourbar:
  motor_axis: [0.990268, 0.0, -0.139173]   # (cos 8 deg, 0, -sin 8 deg) in the finger base frame
  crank_cone_deg: 10.39
  crank_rest_deg: -34.05
  b0: [0.4705, -0.8775, -0.0928]            # pin B direction in the proximal link frame
  stroke_deg: 120.0
  source: "[derived] search over spherical four-bars with the motor axis orthogonal to the flexion axis (as the paper's 'orthogonal rotational axes'): 60 deg flexion over the stroke with the least flexion change over +-20 deg abduction; the coupler arc is derived from the open pose"

# Planar four-bar, MCP abduction (paper Eqs. 14-16). Identical linkage on the four fingers.
planar_fourbar_finger:
  l_s_mm: 5.0
  l_c_mm: 16.279
  l_b_mm: 13.0
  x_b_mm: 16.0
  y_b_mm: -5.0
  theta_s0_deg: 90.0
  branch: -1
  sources:
    l_s_mm: "[design] servo horn radius of a KST X06 (15-tooth spline, short arm)"
    l_b_mm: "[design] base lever; l_s/l_b sets about 0.32 deg of abduction per servo degree"
    x_b_mm: "[design] pivot distance in the palm"
    y_b_mm: "[derived] lever tip 8 mm above the pivot axis line: y_b = 8 - l_b"
    l_c_mm: "[derived] coupler closes the loop with horn and lever parallel at the centre: hypot(16, 8 - 5)"
    theta_s0_deg: "[design] horn perpendicular to the ground link at centre"
    branch: "[derived] the assembly mode with the lever on the coupler's side"

planar_fourbar_thumb:
  l_s_mm: 8.5
  l_c_mm: 15.652
  l_b_mm: 10.0
  x_b_mm: 14.0
  y_b_mm: -8.5
  theta_s0_deg: 90.0
  branch: -1
  sources:
    l_s_mm: "[design] long servo horn for the thumb's 90 deg range"
    l_b_mm: "[design] base lever"
    x_b_mm: "[design] pivot distance"
    y_b_mm: "[derived] lever tip 1.5 mm above the pivot line: y_b = 1.5 - l_b"
    l_c_mm: "[derived] hypot(14, 1.5 - 8.5)"
    theta_s0_deg: "[design] horn perpendicular to the ground link at centre"
    branch: "[derived] the assembly mode with the lever on the coupler's side"

# ---- actuators -------------------------------------------------------------------------
# Actuator coordinates: the input link of each mechanism, in degrees from the open pose:
# servo horn angle (servos), crank angle (linkage motors), worm-wheel angle (thumb worm joints).
# Limits are the used travel; the joint ranges follow from them through the kinematics.
actuators:
  index_abd:  {type: servo, mechanism: planar_fourbar_finger, joint_sign: 1, min_deg: -60.0, max_deg: 60.0}
  middle_abd: {type: servo, mechanism: planar_fourbar_finger, joint_sign: 1, min_deg: -50.0, max_deg: 50.0}
  ring_abd:   {type: servo, mechanism: planar_fourbar_finger, joint_sign: -1, min_deg: -50.0, max_deg: 50.0}
  little_abd: {type: servo, mechanism: planar_fourbar_finger, joint_sign: -1, min_deg: -60.0, max_deg: 60.0}
  thumb_abd:  {type: servo, mechanism: planar_fourbar_thumb, joint_sign: 1, min_deg: -60.0, max_deg: 60.0}
  index_mcp:  {type: dc_motor, motor: n20_298, mechanism: spherical_fourbar, min_deg: 0.0, max_deg: 120.0}
  middle_mcp: {type: dc_motor, motor: n20_298, mechanism: spherical_fourbar, min_deg: 0.0, max_deg: 120.0}
  ring_mcp:   {type: dc_motor, motor: n20_298, mechanism: spherical_fourbar, min_deg: 0.0, max_deg: 120.0}
  little_mcp: {type: dc_motor, motor: n20_298, mechanism: spherical_fourbar, min_deg: 0.0, max_deg: 120.0}
  index_pip:  {type: dc_motor_worm, motor: n20_100, mechanism: crossed_fourbar, min_deg: 0.0, max_deg: 89.02}
  middle_pip: {type: dc_motor_worm, motor: n20_100, mechanism: crossed_fourbar, min_deg: 0.0, max_deg: 89.02}
  ring_pip:   {type: dc_motor_worm, motor: n20_100, mechanism: crossed_fourbar, min_deg: 0.0, max_deg: 89.02}
  little_pip: {type: dc_motor_worm, motor: n20_100, mechanism: crossed_fourbar, min_deg: 0.0, max_deg: 89.02}
  thumb_cmc:  {type: dc_motor_worm, motor: n20_100, mechanism: worm, min_deg: 0.0, max_deg: 95.0}
  thumb_mcp:  {type: dc_motor_worm, motor: n20_100, mechanism: worm, min_deg: 0.0, max_deg: 100.0}
  thumb_ip:   {type: dc_motor_worm, motor: phi6_136, mechanism: worm, min_deg: 0.0, max_deg: 80.0}
  sources:
    servo_limits: "[datasheet] KST X06 default travel +-60 deg (1000-2000 us); middle and ring use +-50 deg of it so the four abduction ranges stay within the paper's 30-40 deg"
    joint_sign: "[design] ring and little linkages are mirrored (servos on the ulnar side), so positive servo rotation spreads every finger away from the middle"
    mcp_limits: "[derived] the spherical four-bar's stroke (spherical_fourbar.stroke_deg)"
    pip_limits: "[derived] the crossed four-bar's fitted stroke (crossed_fourbar.stroke_deg)"
    thumb_worm_limits: "[paper] Table III thumb ranges (CMC flex 95, MCP 100, IP 80 deg): the worm wheel turns the joint directly, so the wheel's travel is the joint's range"
    motors: "[paper] 10 phi12 motors + 1 phi6 motor (Table II); the phi6 fits the thumb's proximal phalanx (IP motor) [design]"

# ---- masses (grams) ------------------------------------------------------------------------
# Link mass = parts inside the link (datasheet masses) + printed structure (mesh volume x
# PLA density x effective fill). Total is summed from the links, not typed in.
masses:
  pla_density_g_cm3: 1.24
  effective_fill: 0.35
  n20_motor_g: 10.0
  phi6_motor_g: 2.0
  servo_g: 6.0
  worm_gear_g: 1.0
  bearing_g: 0.5
  sources:
    pla_density_g_cm3: "[datasheet] PLA 1.24 g/cm3 (NatureWorks Ingeo 4043D)"
    effective_fill: "[estimate] FDM shell of 3 perimeters + 20% infill is about 30-40% of solid"
    n20_motor_g: "[datasheet] GA12-N20 gearmotor 10 g (actuators.md Sec. 0)"
    phi6_motor_g: "[estimate] 6 mm planetary gearmotor (6 x 9 mm motor + 9.7 mm gearbox)"
    servo_g: "[datasheet] KST X06 6.0 g (actuators.md Sec. 3)"
    worm_gear_g: "[estimate] module 0.3-0.5 brass worm + wheel"
    bearing_g: "[estimate] miniature 3 x 6 mm bearing"

# Parts inside each link (counts). Fingers: MCP motor and abduction servo in the palm, PIP
# motor + worm in the proximal phalanx [paper]. Thumb: CMC motor in the palm, MCP motor in the
# metacarpal, IP motor in the proximal phalanx ("located within the proximal phalanx and the
# first metacarpal" [paper]).
link_parts:
  palm: {n20_motor_g: 5, servo_g: 5, worm_gear_g: 1, bearing_g: 5}
  finger_proximal: {n20_motor_g: 1, worm_gear_g: 1}
  thumb_metacarpal: {n20_motor_g: 1, worm_gear_g: 1}
  thumb_proximal: {phi6_motor_g: 1, worm_gear_g: 1}
  source: "[paper] Sec. Hand Mechanism and Thumb Mechanism; Table II counts"

# ---- cost (paper Table II, reproduced as printed) -------------------------------------------
cost:
  items:
    - {item: "phi12 motor", unit_usd: 5.0, number: 10}
    - {item: "phi6 motor", unit_usd: 15.0, number: 1}
    - {item: "KST servo motor", unit_usd: 35.0, number: 4}
    - {item: "Worm gear", unit_usd: 1.5, number: 7}
    - {item: "Bearing", unit_usd: 0.5, number: 5}
    - {item: "3D-printed parts", unit_usd: 50.0, number: null}
    - {item: "CNC machined parts", unit_usd: 80.0, number: null}
    - {item: "Dowel pins and screws", unit_usd: 6.0, number: null}
    - {item: "Hall-effect encoder", unit_usd: 5.0, number: 2}
    - {item: "PCB boards", unit_usd: 5.0, number: 2}
    - {item: "ESP32 controller", unit_usd: 3.0, number: 2}
    - {item: "Electronic wire", unit_usd: 1.0, number: 10}
  paper_total_usd: 390.0
  source: "[paper] Table II. Note: the table lists 4 KST servos while the text names 5 servo motors; the total is reproduced as printed (number null = lump sum)"

# ---- motor layer (issue 3) -----------------------------------------------------------------
# Brushed DC gearmotors: bare-motor constants of the Pololu HPCB 12 V family (the documented
# proxy for the paper's generic phi12 N20 motors, shared/reference/actuators.md Sec. 1).
motors:
  n20_298:                 # MCP flexion (spherical four-bar, no worm): 298:1 N20
    nominal_voltage_v: 12.0
    resistance_ohm: 16.0
    torque_constant_nm_per_a: 0.00306
    back_emf_v_s_per_rad: 0.00306
    no_load_current_a: 0.08
    rotor_inertia_kg_m2: 2.4e-8
    gear_ratio: 297.92
    gear_efficiency: 0.55
    gearbox_torque_limit_nm: 0.196
    encoder_counts_per_motor_rev: 28
    sources:
      nominal_voltage_v: "[paper] rated voltage of 12 V (Sec. Force and Load Performance)"
      resistance_ohm: "[derived] 12 V / 0.75 A stall current (actuators.md 1b)"
      torque_constant_nm_per_a: "[derived] (12 - 0.08 x 16) / 3510 rad/s no-load motor speed (actuators.md 1b)"
      back_emf_v_s_per_rad: "[derived] equal to Kt in SI"
      no_load_current_a: "[datasheet] Pololu HPCB 12V 80 mA"
      rotor_inertia_kg_m2: "[estimate] 1/2 m r^2 with m = 3 g, r = 4 mm (actuators.md 1b)"
      gear_ratio: "[datasheet] Pololu 298:1 (297.92) gearbox; ~110 rpm at 12 V: 120 deg crank stroke in about 0.2 s"
      gear_efficiency: "[derived] 0.9 per spur stage over 5-6 stages (actuators.md 1b)"
      gearbox_torque_limit_nm: "[datasheet] Pololu: 2 kg-cm recommended instantaneous limit for this ratio"
      encoder_counts_per_motor_rev: "[datasheet] generic N20 magnetic encoder 7 PPR x4 (actuators.md 1d)"
  n20_100:                 # PIP (crossed four-bar) and thumb CMC/MCP, each behind a worm stage
    nominal_voltage_v: 12.0
    resistance_ohm: 16.0
    torque_constant_nm_per_a: 0.00306
    back_emf_v_s_per_rad: 0.00306
    no_load_current_a: 0.08
    rotor_inertia_kg_m2: 2.4e-8
    gear_ratio: 100.37
    gear_efficiency: 0.62
    gearbox_torque_limit_nm: 0.196
    encoder_counts_per_motor_rev: 28
    source: "[datasheet] as n20_298 with the Pololu 100:1 gearbox (330 rpm, 1.3 kg-cm stall at 12 V [S]); efficiency 0.62 [derived] from stall torque / (ratio x bare stall torque)"
  phi6_136:                # thumb IP: 6 mm planetary gearmotor behind a worm stage
    nominal_voltage_v: 6.0
    resistance_ohm: 30.0
    torque_constant_nm_per_a: 0.00155
    back_emf_v_s_per_rad: 0.00155
    no_load_current_a: 0.03
    rotor_inertia_kg_m2: 1.5e-9
    gear_ratio: 136.0
    gear_efficiency: 0.53
    gearbox_torque_limit_nm: 0.05
    encoder_counts_per_motor_rev: 28
    sources:
      nominal_voltage_v: "[estimate] 6 mm micro motors are 3-6 V parts; driven from the 12 V rail with duty capped to the 6 V rating (controller.duty_limit_phi6)"
      resistance_ohm: "[estimate] 6 V / 0.2 A stall for a 6 x 9 mm coreless motor"
      torque_constant_nm_per_a: "[derived] (6 - 0.03 x 30) / 3300 rad/s (31-33 krpm, actuators.md Sec. 2)"
      back_emf_v_s_per_rad: "[derived] equal to Kt in SI"
      no_load_current_a: "[estimate]"
      rotor_inertia_kg_m2: "[estimate] 1/2 m r^2 with m = 0.5 g, r = 2.5 mm"
      gear_ratio: "[derived] 3-stage 6 mm planetary ~1:136 (actuators.md Sec. 2)"
      gear_efficiency: "[datasheet] 81% per planetary stage, 3 stages (Citizen Micro, actuators.md 1b)"
      gearbox_torque_limit_nm: "[estimate] ~0.2 kg-cm placeholder (actuators.md Sec. 2)"
      encoder_counts_per_motor_rev: "[design] same Hall encoder class as the N20s"

driver:                    # L9110S H-bridge, one channel per DC motor
  supply_voltage_v: 12.0
  duty_bits: 12
  drop_v: 1.0
  drop_ohm: 2.4
  current_limit_a: 0.8
  sources:
    supply_voltage_v: "[paper] 12 V rated voltage"
    duty_bits: "[datasheet] ESP32 LEDC 12-bit duty at 19.5 kHz (actuators.md Sec. 6)"
    drop_v: "[estimate] fit V_drop = 1.0 V + 2.4 ohm x I to measured L9110S drops (actuators.md Sec. 4)"
    drop_ohm: "[estimate] same fit"
    current_limit_a: "[datasheet] 800 mA continuous per channel"

worm:                      # single-start steel worm on a brass wheel
  wheel_teeth: 20
  module_mm: 0.5
  worm_pitch_diameter_mm: 6.0
  pressure_angle_deg: 20.0
  friction_coefficient: 0.10
  face_width_mm: 6.0
  lewis_form_factor: 0.30
  allowable_bending_stress_mpa: 200.0
  sources:
    wheel_teeth: "[design] 20:1 after the gearmotor: the PIP crank's 89 deg stroke takes about 1 s at 12 V"
    module_mm: "[datasheet] m0.5 miniature worm (actuators.md Sec. 5 table)"
    worm_pitch_diameter_mm: "[datasheet] m0.5, d1 = 6 mm: lead angle 4.76 deg (actuators.md Sec. 5)"
    pressure_angle_deg: "[datasheet] standard 20 deg normal pressure angle"
    friction_coefficient: "[datasheet] greased worm gear 0.1 (actuators.md Sec. 5)"
    face_width_mm: "[design] sized so the wheel carries the PIP motor's own stall torque through the worm (0.86 N m at 12 V) without stripping: 6 mm gives 0.90 N m by Lewis; 4 mm (0.60 N m) would strip at stall. Fits the 17 mm finger"
    lewis_form_factor: "[estimate] Lewis Y for a 20-tooth wheel, about 0.3"
    allowable_bending_stress_mpa: "[estimate] leaded brass CuZn39Pb3 static bending, below its ~250 MPa yield"

servo:                     # KST X06 micro digital servo, abduction
  supply_voltage_v: 7.4
  stall_torque_nm_at_8v4: 0.176
  speed_rad_s: 10.0
  deadband_us: 2.0
  us_per_deg: 8.333
  sources:
    supply_voltage_v: "[design] 2S rail within the X06 HV range (3.8-8.4 V)"
    stall_torque_nm_at_8v4: "[datasheet] 1.8 kgf-cm (actuators.md Sec. 3), scaled linearly with supply voltage"
    speed_rad_s: "[estimate] ~0.1 s/60 deg for HV sub-micro servos (actuators.md Sec. 3)"
    deadband_us: "[estimate] typical digital servo deadband 1-2 us"
    us_per_deg: "[datasheet] 1000-2000 us for -60..+60 deg: 1000/120"

controller:                # ESP32 firmware: PID position loop per DC motor
  firmware_rate_hz: 500.0
  kp_duty_per_rad: 6.0
  ki_duty_per_rad_s: 8.0
  kd_duty_s_per_rad: 0.05
  duty_limit: 1.0
  duty_limit_phi6: 0.5
  integral_limit_duty: 0.5
  sources:
    firmware_rate_hz: "[datasheet] 500 Hz-1 kHz position PID in comparable ESP32 projects (actuators.md Sec. 6)"
    kp_duty_per_rad: "[design] full duty at 1/6 rad (~10 deg) of actuator error"
    ki_duty_per_rad_s: "[design] drives the duty past the H-bridge drop plus motor friction (~0.2 duty) within ~1 s of a 1 deg error"
    kd_duty_s_per_rad: "[design] light damping of the crank motion"
    duty_limit: "[design] full supply"
    duty_limit_phi6: "[derived] 6 V / 12 V supply for the 6 V motor"
    integral_limit_duty: "[design] anti-windup clamp"
