# The bundled FSAE car's front roll stiffness share from 40 to 55 % (the
# total kept at 880 N·m/deg), at 40 and 80 km/h: how the roll distribution
# trades grip for balance, in slow and fast corners. docs/study-format.md.
mmm_study: 1
name: FSAE roll stiffness distribution
setup: ../setups/fsae.yaml
parameters:
  - path: derived.roll_stiffness_front_share_pct
    label: front roll stiffness share (%)
    range: {min: 40, step: 2.5, max: 55}
  - path: simulation.speed_kph
    label: speed (km/h)
    values: [40, 80]
kpis: [grip_g, balance_nm, max_steady_ay_g, stability_index_per_g, tlltd_pct,
       understeer_gradient_deg_per_g, entry_stability_nm_per_deg]
# The limit of this car lies beyond the setup's beta range of +-6 deg: let
# the pre-scan choose the grid (mmm-auto-range.h).
set:
  simulation:
    delta_deg: auto
    beta_deg: auto
