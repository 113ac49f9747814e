# Valid setup whose tyre path is relative to this file (../tyres/minimal.tir).
mmm_setup: 1
vehicle:
  mass: {mass_kg: 280, front_weight_fraction: 0.47, cg_height_m: 0.28}
  geometry: {wheelbase_m: 1.53, track_front_m: 1.22, track_rear_m: 1.18}
  suspension: {roll_stiffness_front_nm_per_deg: 480, roll_stiffness_rear_nm_per_deg: 400}
  tyres:
    front: {model: mf61, tir_file: ../tyres/minimal.tir}
    rear: {model: mf61, tir_file: ../tyres/minimal.tir, pressure_kpa: 90}
