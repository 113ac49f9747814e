# Bad: track_front_m given twice (lines 11 and 13).
mmm_setup: 1
name: linear test car
vehicle:
  mass:
    mass_kg: 280
    front_weight_fraction: 0.47
    cg_height_m: 0.28
  geometry:
    wheelbase_m: 1.53
    track_front_m: 1.22
    track_rear_m: 1.18
    track_front_m: 1.25
  suspension:
    roll_stiffness_front_nm_per_deg: 480
    roll_stiffness_rear_nm_per_deg: 400
  tyres:
    front:
      model: linear
      cornering_stiffness_n_per_rad: 40000
    rear:
      model: linear
      cornering_stiffness_n_per_rad: 45000
