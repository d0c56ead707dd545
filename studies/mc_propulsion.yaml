# Monte Carlo group 3 of docs/models.md: propulsion only, no wind; the burn time follows as
# impulse / thrust.
# Run: build/caliber mc --study studies/mc_propulsion.yaml
monte_carlo:
  name: propulsion
  samples: 10000
  seed: 3
  model: 6dof
  nominal: {wind.speed: 0}
  parameters:
    # About the design's own motor: 1400-2000 N about the framework's 1706 N, 400 N s of
    # its 7848 N s.
    motor.thrust: {distribution: uniform, relative_min: -0.17936694021101995, relative_max: 0.17233294255568588}
    motor.total_impulse: {distribution: normal, relative_sd: 0.051}
