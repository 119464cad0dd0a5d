# DexLink Hand: every number of the dexgrasp model, each with where it comes from.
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
  thumb:  {xyz_mm: [16.0, 36.0, 20.0], rpy_deg: [-5.007, -2.977, -89.739]}
  source: "[derived] x = 0: the MCP axes on the palm's mid-plane; y: 19 mm finger pitch (17 mm width + 2 mm gap), centred on the palm; z: Buchholz et al. 1992 metacarpal length differences (above) from the 92 mm palm. Thumb [design]: CMC on the radial-palmar corner near the wrist as in the human hand; in the open pose the thumb lies along the index side, tilted 5 deg palmar and 3 deg radial (z axis = unit(tan 5, tan 3, 1)), flexing ulnar (x axis = -y palm, orthogonalised); this gives the paper's 88 x 55 mm width and depth"

thumb:
  metacarpal_mm: 47.7
  proximal_mm: 37.2
  distal_mm: 30.0
  width_mm: 17.0
  thickness_mm: 16.0
  pad_depth_mm: 8.0
  cmc_abd_axis: [0.0, 0.0, 1.0]   # in the thumb base frame; flexion axes are +y of each link
  sources:
    metacarpal_mm: "[anthro] Buchholz et al. 1992, thumb metacarpal 0.251 HL"
    proximal_mm: "[anthro] Buchholz et al. 1992, thumb proximal 0.196 HL"
    distal_mm: "[anthro] Buchholz et al. 1992, thumb distal 0.158 HL"
    width_mm: "[paper] same phalanx section as the fingers (17 mm)"
    thickness_mm: "[design] same as the fingers"
    pad_depth_mm: "[design] centre of the thumb pad"
    cmc_abd_axis: "[design] the CMC abduction turns the thumb about its own long axis in the open pose, which swings its flexion plane from across the palm (adducted) to in front of it (opposed), like the human CMC's opposition rotation"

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
  index_mcp:  {type: dc_motor, motor: n20_12v, mechanism: spherical_fourbar, min_deg: 0.0, max_deg: 120.0}
  middle_mcp: {type: dc_motor, motor: n20_12v, mechanism: spherical_fourbar, min_deg: 0.0, max_deg: 120.0}
  ring_mcp:   {type: dc_motor, motor: n20_12v, mechanism: spherical_fourbar, min_deg: 0.0, max_deg: 120.0}
  little_mcp: {type: dc_motor, motor: n20_12v, mechanism: spherical_fourbar, min_deg: 0.0, max_deg: 120.0}
  index_pip:  {type: dc_motor_worm, motor: n20_12v, mechanism: crossed_fourbar, min_deg: 0.0, max_deg: 89.02}
  middle_pip: {type: dc_motor_worm, motor: n20_12v, mechanism: crossed_fourbar, min_deg: 0.0, max_deg: 89.02}
  ring_pip:   {type: dc_motor_worm, motor: n20_12v, mechanism: crossed_fourbar, min_deg: 0.0, max_deg: 89.02}
  little_pip: {type: dc_motor_worm, motor: n20_12v, mechanism: crossed_fourbar, min_deg: 0.0, max_deg: 89.02}
  thumb_cmc:  {type: dc_motor_worm, motor: n20_12v, mechanism: worm, min_deg: 0.0, max_deg: 95.0}
  thumb_mcp:  {type: dc_motor_worm, motor: n20_12v, mechanism: worm, min_deg: 0.0, max_deg: 100.0}
  thumb_ip:   {type: dc_motor_worm, motor: phi6_6v, mechanism: worm, min_deg: 0.0, max_deg: 80.0}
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
