# Ackermann factor of the bundled FSAE car from -0.5 (anti) through 0
# (parallel) to 1 (kinematic Ackermann), at its 70 km/h. In the car's
# quadratic steering map the factor sets the pro-Ackermann term
# c2 = epsilon (t_f / 2 l) c1^2 pi/180 on both wheels. docs/study-format.md.
mmm_study: 1
name: FSAE Ackermann
setup: ../setups/fsae.yaml
parameters:
  - path: derived.ackermann_factor
    label: Ackermann factor epsilon
    range: {min: -0.5, step: 0.25, max: 1.0}
kpis: [grip_g, balance_nm, max_steady_ay_g, stability_index_per_g, entry_control_nm_per_deg,
       understeer_gradient_deg_per_g, yaw_max_nm]
set:
  simulation:
    delta_deg: auto
    beta_deg: auto
