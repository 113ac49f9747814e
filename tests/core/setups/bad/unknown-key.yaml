# Bad: misspelt key on line 6 (mass_kgg for mass_kg).
mmm_setup: 1
name: linear test car
vehicle:
  mass:
    mass_kgg: 280
    front_weight_fraction: 0.47
    cg_height_m: 0.28
  geometry:
    wheelbase_m: 1.53
    track_front_m: 1.22
    track_rear_m: 1.18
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
