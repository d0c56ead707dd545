# Every section and optional key of the design file at once (schema round-trip test).
name: "every section: quotes ' and \" survive"
site:
  altitude: 1305.1 m
  temperature_offset: 7 K
  gravity: 9.80 m/s^2
  latitude: 38.98 deg
  longitude: -110.16 deg
  atmosphere: {file: ../atmosphere/isa_profile.csv}
rail: {length: 18 ft, elevation: 84 deg, friction: 0.4, azimuth: 350 deg}
wind:
  model: power-law
  speed: 3 m/s
  heading: 45 deg
  reference_height: 6 m
  exponent: 0.14
  top: 2000 m
  turbulence: {model: von-karman, intensity: 1.2 m/s, top: 3000 m}
rocket:
  diameter: 6 in
  length: 2.6 m
  roughness: 60 um
  nose: {shape: power, length: 0.6 m, parameter: 0.6, mass: 0.9 kg}
  fins:
    shape: trapezoidal
    count: 4
    root_chord: 0.30 m
    tip_chord: 0.10 m
    span: 0.15 m
    sweep_angle: 40 deg
    thickness: 4 mm
    edges: airfoil
    position: 2.2 m
    cant: 0.5 deg
  boattail: {length: 0.08 m, aft_diameter: 0.12 m}
  rail_buttons: {fore: 1.2 m, aft: 2.1 m, height: 9 mm, diameter: 11 mm}
  mass:
    empty: 24 kg
    adjust: ballast
    ballast_position: 0.7 m
    walls: {nose: {thickness: 3 mm, density: 1850}, body: {thickness: 2 mm, density: 1850}}
    fin_density: 1850
    components:
      - {name: payload, role: payload, mass: 4 kg, shape: cylinder, position: 0.6 m, length: 0.3 m, diameter: 10 cm}
      - {name: recovery, mass: 1.5 kg, shape: point, position: 1.1 m, roll_inertia: 0.002 kg m^2, pitch_inertia: 0.01 kg m^2}
      - {name: motor mount, role: structure, mass: 0.8 kg, shape: hollow-cylinder, position: 1.6 m, length: 0.9 m, diameter: 10 cm, inner_diameter: 9.8 cm}
      - {name: coupler, role: structure, mass: 0.4 kg, shape: tube, position: 1.3 m, length: 0.2 m, diameter: 14.5 cm}
    cg: {empty: 1.5 m}
    inertia:
      empty: {roll: 0.12}
motor:
  total_impulse: 9000 N s
  burn_time: 4 s
  propellant_mass: 8 kg
  nozzle_exit_diameter: 5 cm
  position: 2.55 m
  case: {mass: 3 kg, length: 0.95 m, diameter: 98 mm}
  grain: {outer_diameter: 90 mm, core_diameter: 30 mm, length: 0.8 m, aft_offset: 5 cm}
  structural_ratio: 0.3
  catalog: {folder: ../../motors/toy_catalog, class: K..M, impulse: 1000..9000Ns, diameter: 98 mm, max_length: 0.8 m, top: 2}
aerodynamics:
  cd_file: ../rasaero_like.csv
  interference: classical-barrowman
  moment_reference: 1.4 m
  grid: {alpha_points: 9, alpha_max: 16 deg, beta_points: 5, beta_max: 12 deg, mach: [0.1, 0.4, 0.7]}
recovery:
  body: {attitude_factor: 30}
  parachutes:
    - {name: drogue, cd_area: 0.5 m^2, deploy: delay, delay: 1 s, opening_time: 0.5 s, inflation_exponent: 2, released_by: main}
    - {name: main, cd_area: 120 ft^2, deploy: altitude, altitude: 1500 ft, opening_time: 1.5 s, inflation_exponent: 6}
requirements:
  preset: launch-canada
  apogee: 10000 ft
  apogee_tolerance: 300 ft
  static_margin_min: 1.5
  static_margin_max: 3
  launch_wind_margin: 1.2
  min_launch_wind: 6 m/s
  min_rail_exit_speed: 25 m/s
  min_thrust_to_weight: 4.5
  max_mach: 0.85
  max_acceleration: 12 g
  min_probability: 0.8
  payload_mass: 4 kg
  landing_radius: 2 km
optimization:
  objective: robust
  solver: cobyla
  impulse: {min: 6000 N s, max: 11000 N s}
  empty_mass: {min: 20 kg, max: 28 kg, frozen: true}
  fin_size: {min: 0.1 m, max: 0.2 m}
  design_wind: 4 m/s
  samples: 500
simulation: {model: 6dof, integrator: dopri, step: 0.005 s, tolerance: 1e-9, max_time: 200 s, output_interval: 0.1 s, to_landing: true}
monte_carlo:
  name: "every distribution"
  samples: 50
  seed: 7
  model: 2dof
  integrator: rk4
  tolerance: 1e-6
  nominal: {wind.speed: 0, rail.friction: "0.3"}
  parameters:
    wind.heading: {distribution: uniform, min: 0 deg, max: 360 deg}
    rocket.mass.empty: {distribution: normal, sd: 0.11 kg}
    rail.elevation: {distribution: truncated-normal, mean: 84 deg, relative_sd: 0.01, min: 82 deg, max: 86 deg}
    rail.friction: {distribution: triangular, min: 0.2, mode: 0.4, max: 0.6}
    motor.total_impulse: {distribution: lognormal, median: 9000 N s, sigma: 0.03}
  aero_error: {distribution: uniform, min: -0.3, max: 0.3}
