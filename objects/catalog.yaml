# Grasp objects of dexgrasp: the single source of every object's geometry and provenance.
#
# One entry per object; `name` is the folder objects/<name>/ that
# `python -m dexgrasp.objects.generate` writes (meshes, URDF, README, meta.json).
# Units are in the field names: lengths *_mm, mass_g, density_g_cm3. Shapes and the dimension
# fields each needs: dexgrasp/objects/catalog.py (SHAPES). Frame: objects/README.md.
#
#   category     taxonomy_primitive (3D-printed test shapes, as in the paper's Feix test) or daily
#   source       where the dimensions and mass come from; source_kind says how firm it is:
#                standard | datasheet | reference (published reference data) | derived
#                (computed from a standard/datasheet and a stated density) | typical (a
#                representative retail product, not one specific measured item)
#   friction     assumed Coulomb coefficient of the material against a soft fingertip pad (not
#                measured); the simulated world applies one shared friction model and may
#                ignore it
#   feix         Feix et al. 2016 grasp numbers (1..33) the object is typically grasped with
#   density_g_cm3, fill_fraction   3D-printed objects only: mass_g = solid volume x density x
#                fill (fill: assumed effective solid fraction of the print, not measured)
#
# Printed primitives: PLA, 1.24 g/cm^3 (typical PLA filament datasheet value). Assumed effective
# fill: 0.30 for sections >= 25 mm (20 % infill, 3 perimeters, 4 top/bottom layers), 0.60 for
# 12-20 mm sections, 1.0 (solid) for sections <= 10 mm. Their masses are the generated mesh's
# volume (meta.json volume_cm3) x 1.24 x fill, rounded; tests/test_objects.py checks them.

objects:
  # ---------------------------------------------------------------- taxonomy primitives (PLA)
  - name: prim_cylinder_large
    category: taxonomy_primitive
    shape: cylinder
    dimensions: {diameter_mm: 75.0, height_mm: 150.0}
    mass_g: 245.8
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.30
    source: "Feix taxonomy test object (large-diameter power wrap, ~70-80 mm); 3D-printed as in the paper's Grasp Capacity test; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [1]

  - name: prim_cylinder_medium
    category: taxonomy_primitive
    shape: cylinder
    dimensions: {diameter_mm: 45.0, height_mm: 150.0}
    mass_g: 88.5
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.30
    source: "Feix taxonomy test object (medium wrap, between the large and small diameters); 3D-printed; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [3]

  - name: prim_cylinder_adducted
    category: taxonomy_primitive
    shape: cylinder
    dimensions: {diameter_mm: 35.0, height_mm: 150.0}
    mass_g: 53.5
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.30
    source: "Feix taxonomy test object (adducted-thumb wrap, thumb lying along a ~35 mm cylinder); 3D-printed; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [4]

  - name: prim_cylinder_small
    category: taxonomy_primitive
    shape: cylinder
    dimensions: {diameter_mm: 25.0, height_mm: 150.0}
    mass_g: 27.3
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.30
    source: "Feix taxonomy test object (small-diameter power wrap, ~25-30 mm); 3D-printed; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [2]

  - name: prim_tool_handle
    category: taxonomy_primitive
    shape: capsule
    dimensions: {diameter_mm: 25.0, length_mm: 120.0}
    mass_g: 20.3
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.30
    source: "Feix taxonomy test object (light-tool and index-extension handle, ~25 mm x 120 mm, rounded ends); 3D-printed; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [5, 17]

  - name: prim_cylinder_prismatic
    category: taxonomy_primitive
    shape: cylinder
    dimensions: {diameter_mm: 15.0, height_mm: 100.0}
    mass_g: 13.1
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.60
    source: "Feix taxonomy test object (thin bar held across the finger pads in the prismatic 2/3/4-finger grasps); 3D-printed; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [6, 7, 8]

  - name: prim_hook_bar
    category: taxonomy_primitive
    shape: cylinder
    dimensions: {diameter_mm: 20.0, height_mm: 130.0}
    mass_g: 30.3
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.60
    source: "Feix taxonomy test object (bar for the fixed hook, like a bag or bucket handle); 3D-printed; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [15]

  - name: prim_stick
    category: taxonomy_primitive
    shape: cylinder
    dimensions: {diameter_mm: 12.0, height_mm: 200.0}
    mass_g: 16.8
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.60
    source: "Feix taxonomy test object (long thin stick for the stick and ventral grasps); 3D-printed; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [29, 32]

  - name: prim_rod_pen
    category: taxonomy_primitive
    shape: pen
    dimensions: {diameter_mm: 8.0, length_mm: 140.0, tip_length_mm: 15.0, tip_diameter_mm: 2.0}
    mass_g: 8.2
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 1.0
    source: "Feix taxonomy test object (pen-sized rod with a conical tip for the writing-tripod family); 3D-printed solid; mass = volume x PLA density"
    source_kind: derived
    feix: [20, 21, 23, 25]

  - name: prim_sphere_70
    category: taxonomy_primitive
    shape: sphere
    dimensions: {diameter_mm: 70.0}
    mass_g: 66.2
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.30
    source: "Feix taxonomy test object (power sphere and 4-finger sphere, ~70 mm); 3D-printed as in the paper; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [11, 26]

  - name: prim_sphere_50
    category: taxonomy_primitive
    shape: sphere
    dimensions: {diameter_mm: 50.0}
    mass_g: 24.3
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.30
    source: "Feix taxonomy test object (precision sphere with four fingertips, ~50 mm: four 17 mm fingertips fit side by side on half its circumference, 78.5 mm, where the 40 mm sphere's 62.8 mm leaves no room); 3D-printed; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [13]

  - name: prim_sphere_40
    category: taxonomy_primitive
    shape: sphere
    dimensions: {diameter_mm: 40.0}
    mass_g: 12.4
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.30
    source: "Feix taxonomy test object (precision sphere, ~40 mm); 3D-printed as in the paper; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [13, 28]

  - name: prim_sphere_30
    category: taxonomy_primitive
    shape: sphere
    dimensions: {diameter_mm: 30.0}
    mass_g: 5.2
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.30
    source: "Feix taxonomy test object (3-finger sphere and tripod, ~30 mm); 3D-printed; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [14, 26, 27, 28]

  - name: prim_sphere_20
    category: taxonomy_primitive
    shape: sphere
    dimensions: {diameter_mm: 20.0}
    mass_g: 3.1
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.60
    source: "Feix taxonomy test object (tripod and quadpod, ~20 mm); 3D-printed; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [14, 24, 27, 33]

  - name: prim_bead_6
    category: taxonomy_primitive
    shape: sphere
    dimensions: {diameter_mm: 6.0}
    mass_g: 0.14
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 1.0
    source: "Feix taxonomy test object (lightweight bead, 5-8 mm, for the tip pinch and inferior pincer); 3D-printed solid; mass = volume x PLA density"
    source_kind: derived
    feix: [24, 33]

  - name: prim_disc_70
    category: taxonomy_primitive
    shape: disc
    dimensions: {diameter_mm: 70.0, thickness_mm: 15.0}
    mass_g: 21.4
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.30
    source: "Feix taxonomy test object (power disk, ~70 mm x 15 mm, like a jar lid); 3D-printed as in the paper; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [10, 12]

  - name: prim_disc_40
    category: taxonomy_primitive
    shape: disc
    dimensions: {diameter_mm: 40.0, thickness_mm: 10.0}
    mass_g: 15.5
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 1.0
    source: "Feix taxonomy test object (precision disk, ~40 mm); 3D-printed solid; mass = volume x PLA density"
    source_kind: derived
    feix: [12]

  - name: prim_card
    category: taxonomy_primitive
    shape: card
    dimensions: {length_mm: 85.6, width_mm: 54.0, thickness_mm: 1.0, corner_radius_mm: 3.2}
    mass_g: 5.7
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 1.0
    source: "Feix taxonomy test object (thin card for the lateral pinch and palmar pinch, ID-1 card outline per ISO/IEC 7810, printed 1 mm thick); mass = volume x PLA density"
    source_kind: derived
    feix: [9, 16]

  - name: prim_cube_25
    category: taxonomy_primitive
    shape: box
    dimensions: {length_mm: 25.0, width_mm: 25.0, height_mm: 25.0}
    mass_g: 5.8
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 0.30
    source: "Feix taxonomy test object (small cube for the pinches and prismatic grasps); 3D-printed; mass = volume x PLA density x fill"
    source_kind: derived
    feix: [7, 8, 9]

  - name: prim_plate
    category: taxonomy_primitive
    shape: box
    dimensions: {length_mm: 150.0, width_mm: 100.0, height_mm: 8.0, corner_radius_mm: 5.0}
    mass_g: 148.6
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 1.0
    source: "Feix taxonomy test object (flat plate for the extension type, parallel extension and palmar grasps); 3D-printed solid; mass = volume x PLA density"
    source_kind: derived
    feix: [18, 22, 30]

  - name: prim_ring
    category: taxonomy_primitive
    shape: torus
    dimensions: {outer_diameter_mm: 40.0, inner_diameter_mm: 26.0}
    mass_g: 4.7
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 1.0
    source: "Feix taxonomy test object (small ring, 7 mm round section, for the ring grasp); 3D-printed solid; mass = volume x PLA density"
    source_kind: derived
    feix: [31]

  - name: prim_scissors_large
    category: taxonomy_primitive
    shape: scissors
    dimensions: {length_mm: 180.0, blade_length_mm: 80.0, blade_width_mm: 20.0, thickness_mm: 2.5,
                 ring_outer_diameter_mm: 36.0, ring_inner_diameter_mm: 22.0}
    mass_g: 17.6
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 1.0
    source: "Feix taxonomy test object (scissors for the distal type, as 3D-printed in the paper at several sizes: this is the large one); solid print; mass = volume x PLA density"
    source_kind: derived
    feix: [19]

  - name: prim_scissors_small
    category: taxonomy_primitive
    shape: scissors
    dimensions: {length_mm: 130.0, blade_length_mm: 55.0, blade_width_mm: 15.0, thickness_mm: 2.0,
                 ring_outer_diameter_mm: 28.0, ring_inner_diameter_mm: 18.0}
    mass_g: 7.25
    material: PLA (3D print)
    friction: 0.4
    density_g_cm3: 1.24
    fill_fraction: 1.0
    source: "Feix taxonomy test object (scissors for the distal type, small size); solid print; mass = volume x PLA density"
    source_kind: derived
    feix: [19]

  # ---------------------------------------------------------------- daily objects: balls, food
  - name: tennis_ball
    category: daily
    shape: sphere
    dimensions: {diameter_mm: 67.0}
    mass_g: 57.7
    material: felt-covered rubber
    friction: 0.6
    source: "ITF Rules of Tennis, Appendix I: ball diameter 6.54-6.86 cm, mass 56.0-59.4 g; mid-range values"
    source_kind: standard
    feix: [11, 13, 26, 28]
    notes: "hollow pressurised ball; modelled as a solid sphere (inertia at uniform density)"

  - name: golf_ball
    category: daily
    shape: sphere
    dimensions: {diameter_mm: 42.67}
    mass_g: 45.9
    material: ionomer-covered rubber
    friction: 0.4
    source: "R&A/USGA Rules of Golf equipment rules: diameter not less than 1.680 in (42.67 mm), weight not more than 1.620 oz (45.93 g)"
    source_kind: standard
    feix: [13, 14, 27, 28]
    notes: "dimples not modelled"

  - name: ping_pong_ball
    category: daily
    shape: sphere
    dimensions: {diameter_mm: 40.0}
    mass_g: 2.7
    material: ABS plastic (hollow)
    friction: 0.4
    source: "ITTF Laws of Table Tennis 2.3: ball 40 mm diameter, 2.7 g"
    source_kind: standard
    feix: [13, 14, 27]
    notes: "thin-shelled ball modelled as a solid sphere: its real inertia is ~1.67x the solid-sphere value used"

  - name: baseball
    category: daily
    shape: sphere
    dimensions: {diameter_mm: 73.7}
    mass_g: 145.0
    material: leather over yarn and cork
    friction: 0.6
    source: "MLB Official Baseball Rules 3.01: circumference 9-9.25 in (diameter 72.8-74.8 mm), weight 5-5.25 oz (141.7-148.8 g); mid-range values"
    source_kind: standard
    feix: [11, 13, 26]
    notes: "seams not modelled"

  - name: apple
    category: daily
    shape: ellipsoid
    dimensions: {length_mm: 76.2, width_mm: 76.2, height_mm: 70.0}
    mass_g: 182.0
    material: fruit skin
    friction: 0.5
    source: "USDA FoodData Central, apples, raw, with skin: 1 medium (3 in dia) = 182 g; height 70 mm is a typical value (assumed)"
    source_kind: reference
    feix: [11, 13, 26]

  - name: orange
    category: daily
    shape: sphere
    dimensions: {diameter_mm: 66.7}
    mass_g: 131.0
    material: fruit skin (citrus peel)
    friction: 0.5
    source: "USDA FoodData Central, oranges, raw, all commercial varieties: 1 medium (2-5/8 in dia) = 131 g"
    source_kind: reference
    feix: [11, 13, 26, 28]

  - name: banana
    category: daily
    shape: curved_capsule
    dimensions: {diameter_mm: 36.0, length_mm: 165.0, bow_mm: 30.0}
    mass_g: 118.0
    material: fruit skin (banana peel)
    friction: 0.5
    source: "USDA FoodData Central, bananas, raw: 1 medium (7 to 7-7/8 in long) = 118 g; diameter 36 mm and bow 30 mm are typical values (assumed); straight end-to-end length 165 mm gives ~185 mm along the centre line"
    source_kind: reference
    feix: [3, 6]

  - name: egg
    category: daily
    shape: ellipsoid
    dimensions: {length_mm: 44.0, width_mm: 44.0, height_mm: 57.0}
    mass_g: 57.0
    material: eggshell
    friction: 0.4
    source: "USDA egg grading standards (AMS 56): US Large eggs weigh at least 24 oz per dozen (56.7 g per egg); 57 x 44 mm is a typical large-egg size (assumed)"
    source_kind: standard
    feix: [13, 14, 28]
    notes: "modelled as a symmetric ellipsoid (no pointed end)"

  # ---------------------------------------------------------------- containers
  - name: soda_can
    category: daily
    shape: cylinder
    dimensions: {diameter_mm: 66.0, height_mm: 115.0}
    mass_g: 355.0
    material: aluminium
    friction: 0.35
    source: "standard 330 ml beverage can (EU), 66 mm x 115 mm; mass = 330 ml x 1.04 g/ml (sugared soft drink) + ~12 g empty can"
    source_kind: derived
    feix: [1, 3]
    notes: "full can; necked top and rim not modelled"

  - name: water_bottle
    category: daily
    shape: bottle
    dimensions: {diameter_mm: 65.0, height_mm: 205.0, neck_diameter_mm: 30.0, neck_length_mm: 22.0,
                 shoulder_mm: 45.0}
    mass_g: 515.0
    material: PET plastic
    friction: 0.4
    source: "typical retail 500 ml PET still-water bottle, values typical for the size (not one measured product); PCO 1881 28 mm neck with ~30 mm cap; mass = 500 g water + ~13 g bottle + ~2 g cap"
    source_kind: typical
    feix: [1, 3]
    notes: "full bottle; grip ribs not modelled"

  - name: spray_can
    category: daily
    shape: bottle
    dimensions: {diameter_mm: 65.0, height_mm: 210.0, neck_diameter_mm: 52.0, neck_length_mm: 30.0,
                 shoulder_mm: 12.0}
    mass_g: 420.0
    material: tinplate steel
    friction: 0.3
    source: "typical 400 ml aerosol can (65 mm diameter body, e.g. spray paint), height with cap; full mass typical (not one measured product)"
    source_kind: typical
    feix: [1, 3, 17]
    notes: "the neck part stands for the cap"

  - name: coffee_mug
    category: daily
    shape: mug
    dimensions: {diameter_mm: 82.0, height_mm: 95.0, wall_mm: 6.0, handle_reach_mm: 28.0,
                 handle_height_mm: 70.0, handle_thickness_mm: 12.0}
    mass_g: 340.0
    material: glazed ceramic
    friction: 0.3
    source: "typical 11 oz (325 ml) ceramic mug, the common sublimation-blank size 3.2 x 3.75 in (82 x 95 mm), about 340 g (typical, not one measured product)"
    source_kind: typical
    feix: [3, 15]

  - name: paper_cup
    category: daily
    shape: cup
    dimensions: {top_diameter_mm: 90.0, bottom_diameter_mm: 60.0, height_mm: 110.0, wall_mm: 0.5}
    mass_g: 11.0
    material: paperboard
    friction: 0.5
    source: "typical 12 oz (355 ml) single-wall hot cup, 90 mm top, 60 mm base, 110 mm tall, ~11 g (typical, not one measured product)"
    source_kind: typical
    feix: [3, 31]
    notes: "empty; rolled rim not modelled"

  - name: bowl
    category: daily
    shape: cup
    dimensions: {top_diameter_mm: 150.0, bottom_diameter_mm: 70.0, height_mm: 65.0, wall_mm: 5.0}
    mass_g: 320.0
    material: glazed ceramic
    friction: 0.3
    source: "typical ceramic cereal bowl, 150 mm x 65 mm, ~320 g (typical, not one measured product)"
    source_kind: typical
    feix: [12, 18, 30]
    notes: "curved wall approximated by a straight taper; foot ring not modelled"

  - name: dinner_plate
    category: daily
    shape: cup
    dimensions: {top_diameter_mm: 260.0, bottom_diameter_mm: 180.0, height_mm: 22.0, wall_mm: 5.0}
    mass_g: 560.0
    material: glazed ceramic
    friction: 0.3
    source: "typical 10.25 in (260 mm) ceramic dinner plate, ~560 g (typical, not one measured product)"
    source_kind: typical
    feix: [18, 22, 30]
    notes: "modelled as a shallow open dish with a flat base and straight rim"

  - name: jar_lid
    category: daily
    shape: cup
    dimensions: {top_diameter_mm: 72.0, bottom_diameter_mm: 72.0, height_mm: 12.0, wall_mm: 1.0}
    mass_g: 14.0
    material: tinplate steel
    friction: 0.3
    source: "regular-mouth canning jar (70 mm nominal closure, e.g. Ball/Kerr) lid with screw band, ~72 mm outside, ~14 g (typical values)"
    source_kind: typical
    feix: [10, 12]
    notes: "a cap modelled as a shallow open cylinder (open side +z); threads not modelled"

  - name: bottle_cap
    category: daily
    shape: cup
    dimensions: {top_diameter_mm: 30.0, bottom_diameter_mm: 30.0, height_mm: 12.0, wall_mm: 1.2}
    mass_g: 2.0
    material: HDPE plastic
    friction: 0.4
    source: "typical screw cap for the PCO 1881 (28 mm) soft-drink neck finish, ~30 x 12 mm, ~2 g (typical values)"
    source_kind: typical
    feix: [14, 24, 27]
    notes: "open side +z; knurling and threads not modelled"

  - name: wine_cork
    category: daily
    shape: cylinder
    dimensions: {diameter_mm: 24.0, height_mm: 44.0}
    mass_g: 4.0
    material: natural cork
    friction: 0.6
    source: "common natural wine cork size 24 x 44 mm (typical); mass = 19.9 cm^3 x ~0.2 g/cm^3 cork density"
    source_kind: typical
    feix: [2, 14, 21]

  # ---------------------------------------------------------------- flat objects
  - name: cd
    category: daily
    shape: annulus
    dimensions: {outer_diameter_mm: 120.0, inner_diameter_mm: 15.0, height_mm: 1.2}
    mass_g: 16.0
    material: polycarbonate
    friction: 0.35
    source: "ECMA-130 / IEC 60908 compact disc: 120 mm diameter, 15 mm centre hole, 1.2 mm thick; mass typical 15-20 g"
    source_kind: standard
    feix: [12, 18, 22]

  - name: tape_roll
    category: daily
    shape: annulus
    dimensions: {outer_diameter_mm: 105.0, inner_diameter_mm: 76.2, height_mm: 48.0}
    mass_g: 190.0
    material: BOPP tape on paperboard core
    friction: 0.5
    source: "typical 48 mm x 66 m packaging-tape roll on the industry-standard 3 in (76.2 mm) core; outer diameter and mass estimated for ~50 um tape (typical)"
    source_kind: typical
    feix: [10, 15]

  - name: coin_us_quarter
    category: daily
    shape: disc
    dimensions: {diameter_mm: 24.26, thickness_mm: 1.75}
    mass_g: 5.67
    material: cupronickel-clad copper
    friction: 0.3
    source: "United States Mint coin specifications, quarter dollar: 5.670 g, 24.26 mm diameter, 1.75 mm thick"
    source_kind: standard
    feix: [9, 24, 33]
    notes: "reeded edge and relief not modelled"

  - name: coin_euro_1
    category: daily
    shape: disc
    dimensions: {diameter_mm: 23.25, thickness_mm: 2.33}
    mass_g: 7.5
    material: nickel brass / cupronickel (bimetallic)
    friction: 0.3
    source: "European Central Bank, euro coin specifications, 1 euro: 23.25 mm diameter, 2.33 mm thick, 7.50 g"
    source_kind: standard
    feix: [9, 16, 24]

  - name: credit_card
    category: daily
    shape: card
    dimensions: {length_mm: 85.6, width_mm: 53.98, thickness_mm: 0.76, corner_radius_mm: 3.18}
    mass_g: 4.8
    material: PVC plastic
    friction: 0.4
    source: "ISO/IEC 7810 ID-1 card: 85.60 x 53.98 x 0.76 mm, corner radius 3.18 mm; mass = 3.51 cm^3 x 1.38 g/cm^3 (PVC)"
    source_kind: derived
    feix: [9, 16, 22]

  - name: playing_card
    category: daily
    shape: card
    dimensions: {length_mm: 88.9, width_mm: 63.5, thickness_mm: 0.3, corner_radius_mm: 3.2}
    mass_g: 1.8
    material: coated paperboard
    friction: 0.45
    source: "poker-size playing card 2.5 x 3.5 in (63.5 x 88.9 mm); thickness ~0.3 mm and ~1.8 g per card (a 52-card deck ~94 g) are typical values"
    source_kind: typical
    feix: [9, 16]

  - name: key
    category: daily
    shape: key
    dimensions: {length_mm: 56.0, bow_diameter_mm: 25.0, blade_width_mm: 8.5, thickness_mm: 2.2}
    mass_g: 7.0
    material: nickel-plated brass
    friction: 0.35
    source: "typical house key (pin-tumbler, Kwikset/Yale-style blank), ~56 mm long, 25 mm bow, ~7 g (typical, not one measured key)"
    source_kind: typical
    feix: [16]
    notes: "solid model is heavier than the real key; the catalog mass wins and the inertia is scaled to it"

  - name: smartphone
    category: daily
    shape: card
    dimensions: {length_mm: 146.7, width_mm: 71.5, thickness_mm: 7.65, corner_radius_mm: 10.0}
    mass_g: 173.0
    material: glass and aluminium
    friction: 0.35
    source: "Apple iPhone 13 technical specifications: 146.7 x 71.5 x 7.65 mm, 173 g; corner radius ~10 mm estimated (not in the datasheet)"
    source_kind: datasheet
    feix: [6, 18, 22]
    notes: "camera bump and edge rounding not modelled"

  - name: tv_remote
    category: daily
    shape: box
    dimensions: {length_mm: 170.0, width_mm: 45.0, height_mm: 22.0, corner_radius_mm: 8.0}
    mass_g: 110.0
    material: ABS plastic
    friction: 0.4
    source: "typical TV remote control with 2 AAA cells, ~170 x 45 x 22 mm, ~110 g (typical, not one measured product)"
    source_kind: typical
    feix: [4, 6, 17]

  - name: book_a5
    category: daily
    shape: box
    dimensions: {length_mm: 210.0, width_mm: 148.0, height_mm: 16.0}
    mass_g: 388.0
    material: paper
    friction: 0.5
    source: "ISO 216 A5 paperback (148 x 210 mm), 300 pages of 80 g/m^2 paper: 150 leaves x 0.0311 m^2 x 80 g/m^2 = 373 g + ~15 g cover; 150 leaves x ~0.1 mm + cover = 16 mm"
    source_kind: derived
    feix: [18, 22, 30]

  - name: tissue_box
    category: daily
    shape: box
    dimensions: {length_mm: 240.0, width_mm: 120.0, height_mm: 90.0}
    mass_g: 230.0
    material: paperboard
    friction: 0.5
    source: "typical flat facial-tissue box (~150 two-ply tissues), ~240 x 120 x 90 mm, ~230 g (typical, not one measured product)"
    source_kind: typical
    feix: [18, 22]
    notes: "full box, dispensing slot not modelled; very low mean density"

  - name: cereal_box
    category: daily
    shape: box
    dimensions: {length_mm: 195.0, width_mm: 70.0, height_mm: 300.0}
    mass_g: 540.0
    material: paperboard
    friction: 0.5
    source: "typical 500 g breakfast-cereal carton, ~195 x 70 x 300 mm, 500 g contents + ~40 g carton and liner (typical, not one measured product)"
    source_kind: typical
    feix: [18, 22]

  - name: matchbox
    category: daily
    shape: box
    dimensions: {length_mm: 53.0, width_mm: 36.0, height_mm: 16.0}
    mass_g: 10.0
    material: paperboard
    friction: 0.5
    source: "typical household safety-match box, ~53 x 36 x 16 mm, ~10 g full (typical)"
    source_kind: typical
    feix: [7, 8, 9]

  - name: sticky_notes
    category: daily
    shape: box
    dimensions: {length_mm: 76.0, width_mm: 76.0, height_mm: 10.0}
    mass_g: 43.0
    material: paper
    friction: 0.5
    source: "3 x 3 in (76 x 76 mm) sticky-note pad of 100 sheets (e.g. Post-it 654 size); mass = 100 x 0.00578 m^2 x ~75 g/m^2 paper (typical paper weight)"
    source_kind: typical
    feix: [9, 22]

  - name: ruler
    category: daily
    shape: box
    dimensions: {length_mm: 310.0, width_mm: 30.0, height_mm: 2.5}
    mass_g: 27.4
    material: acrylic (PMMA)
    friction: 0.4
    source: "typical 30 cm clear ruler (310 x 30 x 2.5 mm); mass = 23.25 cm^3 x 1.18 g/cm^3 (PMMA)"
    source_kind: typical
    feix: [16, 22]

  # ---------------------------------------------------------------- small blocks
  - name: rubiks_cube
    category: daily
    shape: box
    dimensions: {length_mm: 57.0, width_mm: 57.0, height_mm: 57.0, corner_radius_mm: 3.0}
    mass_g: 100.0
    material: ABS plastic
    friction: 0.4
    source: "Rubik's Cube 3x3 (original brand size 57 mm edge), ~100 g (typical mass)"
    source_kind: typical
    feix: [6, 7, 11]

  - name: die
    category: daily
    shape: box
    dimensions: {length_mm: 16.0, width_mm: 16.0, height_mm: 16.0, corner_radius_mm: 1.5}
    mass_g: 4.8
    material: acrylic (PMMA)
    friction: 0.4
    source: "standard 16 mm (5/8 in) six-sided game die (typical size); mass = 16^3 mm^3 x 1.18 g/cm^3 (PMMA)"
    source_kind: typical
    feix: [9, 14, 24]
    notes: "only the vertical edges are rounded; pips not modelled"

  - name: eraser
    category: daily
    shape: box
    dimensions: {length_mm: 65.0, width_mm: 23.0, height_mm: 13.0, corner_radius_mm: 1.0}
    mass_g: 25.0
    material: PVC (vinyl eraser)
    friction: 0.8
    source: "typical block eraser of the Staedtler Mars plastic 526 50 size (65 x 23 x 13 mm); mass = 19.4 cm^3 x ~1.3 g/cm^3 (vinyl eraser, assumed)"
    source_kind: typical
    feix: [7, 8, 9]

  - name: usb_stick
    category: daily
    shape: box
    dimensions: {length_mm: 41.7, width_mm: 17.5, height_mm: 7.3, corner_radius_mm: 2.0}
    mass_g: 2.5
    material: ABS plastic
    friction: 0.4
    source: "SanDisk Cruzer Blade product datasheet: 41.7 x 17.5 x 7.3 mm; mass ~2.5 g typical (not in the datasheet)"
    source_kind: datasheet
    feix: [9, 16, 24]

  - name: hex_nut_m8
    category: daily
    shape: hex_nut
    dimensions: {across_flats_mm: 13.0, height_mm: 6.8, hole_diameter_mm: 7.19}
    mass_g: 5.6
    material: zinc-plated steel
    friction: 0.3
    source: "ISO 4032 M8 hexagon nut: width across flats s = 13 mm, height m = 6.8 mm; hole at the thread pitch diameter 7.19 mm; mass = (146.4 - 40.6) mm^2 x 6.8 mm x 7.85 g/cm^3"
    source_kind: derived
    feix: [9, 14, 24, 33]
    notes: "the nut of the paper's snap-ring-pliers demo is of this kind"

  # ---------------------------------------------------------------- cylinders, writing tools
  - name: aa_battery
    category: daily
    shape: cylinder
    dimensions: {diameter_mm: 14.5, height_mm: 50.5}
    mass_g: 23.0
    material: nickel-plated steel can
    friction: 0.3
    source: "IEC 60086-2 LR6 (AA): diameter 13.5-14.5 mm, height 49.2-50.5 mm (maximum values used); 23 g from the Energizer E91 product datasheet"
    source_kind: standard
    feix: [9, 14, 20]
    notes: "positive terminal nub not modelled"

  - name: aaa_battery
    category: daily
    shape: cylinder
    dimensions: {diameter_mm: 10.5, height_mm: 44.5}
    mass_g: 11.5
    material: nickel-plated steel can
    friction: 0.3
    source: "IEC 60086-2 LR03 (AAA): diameter 9.5-10.5 mm, height 43.3-44.5 mm (maximum values used); 11.5 g from the Energizer E92 product datasheet"
    source_kind: standard
    feix: [9, 14, 24]

  - name: glue_stick
    category: daily
    shape: cylinder
    dimensions: {diameter_mm: 28.0, height_mm: 98.0}
    mass_g: 35.0
    material: PP plastic
    friction: 0.4
    source: "typical 20-22 g glue stick (UHU stic / Pritt size), ~28 x 98 mm, ~35 g with tube and cap (typical)"
    source_kind: typical
    feix: [2, 14]

  - name: lipstick
    category: daily
    shape: cylinder
    dimensions: {diameter_mm: 20.0, height_mm: 75.0}
    mass_g: 25.0
    material: aluminium / ABS case
    friction: 0.35
    source: "typical lipstick bullet case, ~20 x 75 mm, ~25 g (typical)"
    source_kind: typical
    feix: [14, 21]

  - name: marker
    category: daily
    shape: pen
    dimensions: {diameter_mm: 17.0, length_mm: 138.0, tip_length_mm: 12.0, tip_diameter_mm: 5.0}
    mass_g: 14.0
    material: PP plastic
    friction: 0.4
    source: "typical chisel-tip whiteboard marker with cap (EXPO-size), ~17 x 138 mm, ~14 g (typical)"
    source_kind: typical
    feix: [2, 14, 20]

  - name: ballpoint_pen
    category: daily
    shape: pen
    dimensions: {diameter_mm: 8.0, length_mm: 149.0, tip_length_mm: 15.0, tip_diameter_mm: 1.5}
    mass_g: 6.0
    material: polystyrene plastic
    friction: 0.4
    source: "typical disposable stick ballpoint pen with cap (BIC Cristal-type), ~8 x 149 mm, ~6 g (typical)"
    source_kind: typical
    feix: [20, 21, 23, 25]
    notes: "hexagonal barrel modelled round; cap clip not modelled"

  - name: pencil
    category: daily
    shape: pen
    dimensions: {diameter_mm: 7.5, length_mm: 175.0, tip_length_mm: 20.0, tip_diameter_mm: 1.0}
    mass_g: 5.0
    material: lacquered wood (cedar)
    friction: 0.5
    source: "typical sharpened HB wood-cased pencil, 7.5 in blank (190 mm) sharpened to ~175 mm, ~7 mm across flats, ~5 g (typical)"
    source_kind: typical
    feix: [20, 23, 25]
    notes: "hexagonal section modelled round"

  - name: chopstick
    category: daily
    shape: pen
    dimensions: {diameter_mm: 7.0, length_mm: 230.0, tip_length_mm: 170.0, tip_diameter_mm: 3.0}
    mass_g: 6.0
    material: lacquered wood
    friction: 0.45
    source: "typical Japanese-style wooden chopstick (one of a pair), 230 mm tapering from ~7 to ~3 mm, ~6 g (typical)"
    source_kind: typical
    feix: [20, 21]

  # ---------------------------------------------------------------- cutlery and tools
  - name: spoon
    category: daily
    shape: spoon
    dimensions: {length_mm: 190.0, head_length_mm: 60.0, head_width_mm: 42.0, head_thickness_mm: 12.0,
                 handle_width_mm: 12.0, handle_thickness_mm: 3.0}
    mass_g: 45.0
    material: stainless steel
    friction: 0.3
    source: "typical stainless-steel table spoon, ~190 mm, bowl ~60 x 42 mm, ~45 g (typical, not one measured product)"
    source_kind: typical
    feix: [21, 25]
    notes: "the bowl is modelled as a solid ellipsoid 12 mm deep (its concavity is not modelled)"

  - name: fork
    category: daily
    shape: fork
    dimensions: {length_mm: 190.0, head_length_mm: 60.0, head_width_mm: 25.0, head_thickness_mm: 3.0,
                 handle_width_mm: 12.0, handle_thickness_mm: 3.0}
    mass_g: 45.0
    material: stainless steel
    friction: 0.3
    source: "typical stainless-steel table fork, ~190 mm, head ~60 x 25 mm, ~45 g (typical, not one measured product)"
    source_kind: typical
    feix: [17, 21, 25]
    notes: "tines modelled as a solid plate; the handle is flat and straight"

  - name: table_knife
    category: daily
    shape: knife
    dimensions: {length_mm: 230.0, head_length_mm: 115.0, head_width_mm: 20.0, head_thickness_mm: 2.0,
                 handle_width_mm: 16.0, handle_thickness_mm: 8.0}
    mass_g: 80.0
    material: stainless steel
    friction: 0.3
    source: "typical stainless-steel table knife, ~230 mm with a ~115 mm blade, ~80 g (typical, not one measured product)"
    source_kind: typical
    feix: [5, 17]

  - name: toothbrush
    category: daily
    shape: toothbrush
    dimensions: {length_mm: 190.0, head_length_mm: 28.0, head_width_mm: 12.0, head_thickness_mm: 16.0,
                 handle_width_mm: 12.0, handle_thickness_mm: 8.0}
    mass_g: 17.0
    material: PP plastic
    friction: 0.4
    source: "typical manual toothbrush, ~190 mm, head 28 x 12 mm with ~11 mm bristle tuft, ~17 g (typical)"
    source_kind: typical
    feix: [5, 17, 21]

  - name: screwdriver
    category: daily
    shape: screwdriver
    dimensions: {length_mm: 210.0, handle_diameter_mm: 32.0, handle_length_mm: 105.0, shaft_diameter_mm: 6.0}
    mass_g: 85.0
    material: steel shaft, PP handle
    friction: 0.4
    source: "typical PH2 x 100 mm screwdriver, ~210 mm overall, 32 mm handle, ~85 g (typical, not one measured product)"
    source_kind: typical
    feix: [2, 3, 5]

  - name: hammer
    category: daily
    shape: hammer
    dimensions: {length_mm: 330.0, handle_diameter_mm: 32.0, head_length_mm: 130.0, head_width_mm: 28.0,
                 head_height_mm: 32.0}
    mass_g: 600.0
    material: steel head, wooden handle
    friction: 0.45
    source: "typical 16 oz claw hammer: nominal 16 oz (454 g) head + ~150 g handle, ~330 mm long (typical)"
    source_kind: typical
    feix: [2, 3]
    notes: "uniform density: the real hammer's centre of mass sits nearer the head than modelled"

  - name: pliers
    category: daily
    shape: pliers
    dimensions: {length_mm: 180.0, head_length_mm: 50.0, head_width_mm: 22.0, thickness_mm: 12.0,
                 handle_spread_mm: 55.0, handle_width_mm: 18.0}
    mass_g: 250.0
    material: chrome-vanadium steel
    friction: 0.4
    source: "typical 180 mm combination pliers (DIN ISO 5746 size), ~250 g (typical, not one measured product)"
    source_kind: typical
    feix: [2, 3, 4]
    notes: "closed; handle grips and the joint not modelled"

  - name: scissors
    category: daily
    shape: scissors
    dimensions: {length_mm: 210.0, blade_length_mm: 95.0, blade_width_mm: 22.0, thickness_mm: 2.5,
                 ring_outer_diameter_mm: 38.0, ring_inner_diameter_mm: 24.0}
    mass_g: 85.0
    material: stainless steel blades, plastic handles
    friction: 0.4
    source: "typical 8 in (210 mm) all-purpose office scissors, ~85 g (typical, not one measured product)"
    source_kind: typical
    feix: [19]

  - name: wrench
    category: daily
    shape: wrench
    dimensions: {length_mm: 170.0, head_diameter_mm: 24.0, thickness_mm: 6.0, shank_width_mm: 12.0,
                 ring_inner_diameter_mm: 13.0}
    mass_g: 80.0
    material: chrome-vanadium steel
    friction: 0.3
    source: "typical 13 mm combination spanner (DIN 3113 form A size), ~170 mm, ~80 g (typical, not one measured product)"
    source_kind: typical
    feix: [2, 3, 4]
    notes: "ring and open end both in the plane; the real ring end is offset 15 degrees"

  # ---------------------------------------------------------------- other
  - name: light_bulb
    category: daily
    shape: bulb
    dimensions: {globe_diameter_mm: 60.0, length_mm: 110.0, base_diameter_mm: 26.5, base_length_mm: 24.0}
    mass_g: 55.0
    material: glass / polycarbonate globe, aluminium base
    friction: 0.3
    source: "ANSI C78.20 A19 bulb outline (60 mm diameter, ~110 mm maximum overall length) with an E26 (ANSI C81.61, 26 mm) screw base; mass ~55 g typical for an LED A19"
    source_kind: standard
    feix: [13, 14, 26, 28]
    notes: "screw thread not modelled"

  - name: computer_mouse
    category: daily
    shape: dome
    dimensions: {length_mm: 99.0, width_mm: 60.0, height_mm: 39.0}
    mass_g: 75.2
    material: ABS plastic
    friction: 0.4
    source: "Logitech M185 wireless mouse product specifications: 99 x 60 x 39 mm, 75.2 g with battery"
    source_kind: datasheet
    feix: [11, 30]
    notes: "shape approximated by a half ellipsoid"
