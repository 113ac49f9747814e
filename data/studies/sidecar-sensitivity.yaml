# The bundled sidecar's sensitivity to its alignment, one parameter at a
# time (docs/study-format.md, "sweeps"): front camber -3..+3 deg, side-wheel
# camber, three front toe settings and the front wheel's lateral offset from
# the rear +-10 mm around the setup's 45 mm. Every KPI for left and right
# turns (the sidecar is not symmetric).
mmm_study: 1
name: Sidecar alignment sensitivity
setup: ../setups/sidecar.yaml
sweeps:
  - name: front_camber
    parameters:
      - path: vehicle.wheels.front.static_camber_deg
        label: front camber (deg)
        range: {min: -3, step: 1.5, max: 3}
  - name: side_camber
    parameters:
      - path: vehicle.wheels.side.static_camber_deg
        label: side-wheel camber (deg)
        range: {min: -3, step: 1.5, max: 0}
  - name: front_toe
    parameters:
      - path: vehicle.wheels.front.static_toe_deg
        label: front toe (deg, toe-in positive; 0.1146 = 2 mm on 1 m)
        values: [-0.1146, 0, 0.1146]
  - name: front_rear_offset
    parameters:
      - path: vehicle.wheels.front.y_m
        label: front wheel offset from the setup's (m)
        offset: true
        values: [-0.01, -0.005, 0, 0.005, 0.01]
kpis: [grip_g, balance_nm, max_steady_ay_g, stability_index_per_g, grip_ratio_limit]
# The right-turn limit lies beyond the setup's beta range: let the pre-scan
# choose the grid for every variant.
set:
  simulation:
    delta_deg: auto
    beta_deg: auto
