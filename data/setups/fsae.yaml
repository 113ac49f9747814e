# A typical Formula SAE car of about 2025, mmm's bundled default setup.
#
# These are typical FSAE design values, not any team's car: each number is a
# round figure in the range that FSAE cars publish or that the rules and the
# usual 10-inch packages lead to. data/setups/README.md says where each one
# comes from; docs/setup-format.md documents every key.
mmm_setup: 1
name: FSAE car (typical, 2025)
notes: |
  Typical Formula SAE car with aero, on mmm's bundled illustrative 10-inch
  slick (MF6.1), whose grip is already at track level (friction scale 1).
  Not a specific team's car. Roll gradient about 0.7 deg/g, TLLTD about 51 %
  front. Sources of the numbers: data/setups/README.md.

vehicle:
  type: car
  mass:
    mass_kg: 280                  # car ~210 kg + 70 kg driver
    front_weight_fraction: 0.47   # slightly rear-biased, as most RWD FSAE cars
    cg_height_m: 0.28             # with driver
    yaw_inertia_kgm2: 100         # ~ m (l^2 + t^2) / 12 plus the driver's share
  geometry:
    wheelbase_m: 1.53             # rule minimum 1.525 m
    track_front_m: 1.22
    track_rear_m: 1.18
  suspension:
    unsprung_mass_front_kg: 18    # 2 x 9 kg: wheel, tyre, upright, brake
    unsprung_mass_rear_kg: 18
    unsprung_cg_height_front_m: 0.2   # about the wheel centre of a 10 in tyre
    unsprung_cg_height_rear_m: 0.2
    roll_centre_height_front_m: 0.03
    roll_centre_height_rear_m: 0.05
    roll_stiffness_front_nm_per_deg: 480  # springs + anti-roll bar, at the wheels
    roll_stiffness_rear_nm_per_deg: 400   # -> ~0.69 deg/g, TLLTD ~51 % (MODEL.md §5)
  steering:
    mode: quadratic
    # Road-wheel angle (deg) against handwheel angle (deg), fitted from the
    # kinematics: 0.22 road-wheel deg per handwheel deg (about 110 deg of
    # handwheel for 24 deg of lock) and slight pro-Ackermann (about 30 % of
    # kinematic Ackermann: the inside wheel turns 1.3 deg more than the outside
    # at 80 deg of handwheel).
    left_c1: 0.22
    left_c2_per_deg: 0.0001
    right_c1: 0.22
    right_c2_per_deg: -0.0001
    # The same map as a ratio and an Ackermann factor (used in mode ratio_ackermann):
    # 0.0001 = epsilon (t_f / 2 l) tau^2 pi / 180 with epsilon ~0.3.
    steering_ratio: 0.22
    ackermann_factor: 0.3
  alignment:
    static_toe_front_deg: -0.1    # slight toe-out (negative: toe-in is positive)
    static_toe_rear_deg: 0.1      # slight toe-in for stability
    static_camber_front_deg: -1.5
    static_camber_rear_deg: -1
  camber_kinematics:
    # Left wheel relative to the ground against roll (deg/deg); -1 would be a
    # wheel fixed to the body, so -0.7 recovers 30 % of the roll.
    roll_camber_front_c1: -0.7
    roll_camber_front_c2_per_deg: 0.01
    roll_camber_rear_c1: -0.75
    roll_camber_rear_c2_per_deg: 0.008
    # The kingpin tilts with the wheel: KPI relative to the ground changes by
    # minus the camber change; roll hardly changes caster (pitch does).
    kpi_front_deg: 6
    kpi_front_c1: 0.7
    kpi_front_c2_per_deg: -0.01
    caster_front_deg: 5
    caster_front_c1: 0
  aero:
    air_density_kg_per_m3: 1.225  # ISA sea level
    downforce_cla_m2: 3           # front and rear wings, undertray
    aero_balance_front: 0.45
    drag_cda_m2: 1.4
  drive:
    rear_axle_driven: false       # free rolling, as the seed tool (MODEL.md §2)
  tyres:
    front:
      model: mf61
      tir_file: ../tyres/fsae-10in-slick.tir
      pressure_kpa: 83            # 12 psi
      friction_scale: 1           # the bundled tyre is at track level; a raw TTC
                                  # rig fit needs about 0.6-0.7 (MODEL.md §7, README.md)
      mirror: auto
    rear:
      model: mf61
      tir_file: ../tyres/fsae-10in-slick.tir
      pressure_kpa: 83
      friction_scale: 1
      mirror: auto

# The seed tool's default grid: 33 x 25 points at 70 km/h.
simulation:
  speed_kph: 70
  delta_deg: {min: -80, step: 5, max: 80}   # handwheel angle
  beta_deg: {min: -6, step: 0.5, max: 6}
  relaxation: 0.5
  tolerance_mps2: 1.0e-6
  max_iterations: 200
  tyre_limits: false
