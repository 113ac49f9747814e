# An F1 racing sidecar (600 cc, Dutch championship class), mmm's bundled
# three-wheeler (MODEL.md §10).
#
# Modelled on seed data of such a sidecar: total 442 kg with the crew on
# board, corner weights front 123 / rear 210 / side 109 kg, wheelbase 2150-2200
# mm, side wheel 1150 mm ahead of the rear, front-rear lateral offset 30-65 mm,
# side-wheel toe-in 2 mm on 1 m, side camber 0-3 deg, 20 deg of front lock.
# The track (side wheel 1.15 m from the rear wheel), the crew (driver 75 kg,
# counted in the vehicle; passenger 65 kg), the heights, the passenger's
# positions and the aero are plausible choices of mmm's, not measured: see
# data/setups/README.md. The tyres are mmm's illustrative files.
#
# Chassis frame: origin at the rear wheel's contact patch, x forward, y left,
# z up from the ground. The side wheel is on the left.
mmm_setup: 1
name: F1 sidecar (600 cc, side wheel left)
notes: |
  Seed-based F1 sidecar with the side wheel on the left, on mmm's bundled
  illustrative sidecar slicks. Corner weights as weighed with the crew on
  board; track width, crew masses and positions are mmm's choices. The rear
  wheel is driven (drag, rolling resistance, combined slip: MODEL.md §8).

vehicle:
  type: sidecar
  wheels:
    front:
      x_m: 2.175                  # wheelbase 2150-2200 mm
      y_m: 0.045                  # offset 30-65 mm towards the side wheel
      static_toe_deg: 0
      static_camber_deg: 0
      tyre:
        model: mf61
        tir_file: ../tyres/sidecar-front-8.2-20-13.tir   # 504 mm diameter
        pressure_kpa: 160
        friction_scale: 1         # the bundled tyres are at track level
        mirror: auto
    rear:
      x_m: 0
      y_m: 0
      static_toe_deg: 0
      static_camber_deg: 0
      tyre:
        model: mf61
        tir_file: ../tyres/sidecar-rear-10.0-20.5-14.tir  # 520 mm diameter
        pressure_kpa: 160
        friction_scale: 1
        mirror: auto
    side:
      x_m: 1.15                   # 1150 mm ahead of the rear wheel
      y_m: 1.15                   # track width: mmm's choice (1.1-1.2 m)
      static_toe_deg: 0.1146      # toe-in 2 mm on 1 m = atan(0.002) in deg
      static_camber_deg: -1.5     # within the seed's 0-3 deg, top towards the bike
      roll_camber_c1: 0           # no roll (roll_gradient 0)
      tyre:
        model: mf61
        tir_file: ../tyres/sidecar-side-10.0-20-13.tir    # 504 mm diameter
        pressure_kpa: 160
        friction_scale: 1
        mirror: auto              # a LEFT file on a wheel left of the CG: as written
  masses:
    input: corner_weights         # x and y of the CG from the scales
    vehicle_cg_height_m: 0.30     # vehicle with the lying driver: low, mmm's choice
    yaw_inertia_kgm2: 200         # ~ m (l^2 + t^2) / 12
    corner_weights:
      front_kg: 123
      rear_kg: 210
      side_kg: 109                # total 442 kg
      crew_on_board: true         # weighed with driver and passenger (at rest)
    passenger:
      mass_kg: 65
      x_m: 0.6                    # kneeling on the platform behind the side wheel
      rest: {y_m: 0.55, z_m: 0.30}
      left_turn: {y_m: 1.0, z_m: 0.25}    # hanging out over the side wheel
      right_turn: {y_m: -0.1, z_m: 0.45}  # over the rear wheel, higher up
      ay_shift_g: 0.5             # fully moved at 0.5 g
      fixed: false
  chassis:
    handlebar_ratio: 1            # front wheel angle = handlebar angle
    roll_gradient_deg_per_g: 0    # stiff chassis, no roll modelled
  aerodynamics:
    air_density_kg_per_m3: 1.225
    downforce_cla_m2: 0.3         # bodywork, no wings: mmm's choice
    drag_cda_m2: 0.55
    centre_of_pressure_x_m: 1.0
    centre_of_pressure_y_m: 0.4   # between the bike and the chair
  drivetrain:
    rear_wheel_driven: true

simulation:
  speed_kph: 95
  delta_deg: {min: -20, step: 1, max: 20}   # handlebar angle, 20 deg of lock
  beta_deg: {min: -6, step: 0.5, max: 6}
  relaxation: 0.5
  tolerance_mps2: 1.0e-6
  max_iterations: 200
  tyre_limits: false
