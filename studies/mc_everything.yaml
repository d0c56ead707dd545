# Monte Carlo group 4 of docs/models.md: everything together (the framework's table), with
# each spread about the design's own value (no mean given) and the spreads of the motor and
# the inertias relative to it (the framework's 393 N s of 7848 N s, 1400-2000 N about
# 1706 N, 10 % of each inertia), so that the study carries over to another rocket. This is
# the study `caliber design` and `caliber mc` without a study fly (a test holds them equal).
# Run: build/caliber mc --study studies/mc_everything.yaml
monte_carlo:
  name: everything
  samples: 20000
  seed: 4
  model: 6dof
  parameters:
    wind.speed: {distribution: normal, mean: 0 m/s, sd: 2.3 m/s}
    wind.heading: {distribution: uniform, min: 0 deg, max: 360 deg}
    rocket.mass.empty: {distribution: normal, sd: 0.11 kg}
    rail.elevation: {distribution: normal, sd: 0.66 deg}
    rail.friction: {distribution: normal, sd: 0.1}
    rocket.mass.inertia.loaded.roll: {distribution: normal, relative_sd: 0.1}
    rocket.mass.inertia.loaded.pitch: {distribution: normal, relative_sd: 0.1}
    rocket.mass.inertia.loaded.yaw: {distribution: normal, relative_sd: 0.1}
    rocket.mass.inertia.empty.roll: {distribution: normal, relative_sd: 0.1}
    rocket.mass.inertia.empty.pitch: {distribution: normal, relative_sd: 0.1}
    rocket.mass.inertia.empty.yaw: {distribution: normal, relative_sd: 0.1}
    rocket.mass.cg.loaded: {distribution: normal, sd: 0.021 m}
    rocket.mass.cg.empty: {distribution: normal, sd: 0.021 m}
    motor.total_impulse: {distribution: normal, relative_sd: 0.05}
    motor.thrust: {distribution: uniform, relative_min: -0.17936694021101995, relative_max: 0.17233294255568588}
  aero_error: {distribution: uniform, min: -0.3, max: 0.3}
