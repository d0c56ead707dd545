# resolved configuration written by caliber (SI units, angles in rad; loads back as is)
name: "irec-3km"
site:
  altitude: 1305.1 m
  temperature_offset: 0 K
  gravity: 9.80665 m/s^2
rail:
  length: 5.48 m
  elevation: 1.4486232791552935 rad
  friction: 0.5
wind:
  speed: 5 m/s
  heading: 1.5707963267948966 rad
rocket:
  diameter: 0.127 m
  length: 2.38 m
  roughness: 1.9999999999999998e-05 m
  nose:
    shape: ellipsoid
    length: 0.254 m
  fins:
    shape: clipped-delta
    count: 3
    thickness: 0.005 m
    edges: rounded
    size: 0.125 m
    position: aft
  mass:
    empty: 21.9 kg
    adjust: structure
    cg:
      loaded: 1.61 m
      empty: 1.5 m
    inertia:
      loaded:
        roll: 0.079 kg m^2
        pitch: 10.743 kg m^2
        yaw: 10.743 kg m^2
      empty:
        roll: 0.066 kg m^2
        pitch: 8.93 kg m^2
        yaw: 8.93 kg m^2
motor:
  thrust: 1706 N
  burn_time: 4.6 s
  isp: 112 s
  scaling: fixed
  nozzle_exit_diameter: 0 m
  position: aft
aerodynamics:
  cd: 0.3
  interference: slender-body
  moment_reference: 1.5 m
  grid:
    alpha_points: 20
    alpha_max: 0.3490658503988659 rad
    beta_points: 30
    beta_max: 0.3490658503988659 rad
    mach: [0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 1, 1.05, 1.1, 1.15, 1.2, 1.3, 1.4, 1.5, 1.75, 2]
requirements:
  apogee: 3000 m
  apogee_tolerance: 100 m
  static_margin_min: 1
  static_margin_max: 2
  payload_mass: 4.5 kg
optimization:
  objective: min-impulse
  solver: slsqp
  impulse:
    min: 4000 N s
    max: 12000 N s
    frozen: false
  empty_mass:
    min: 18 kg
    max: 26 kg
    frozen: false
  fin_size:
    min: 0.06 m
    max: 0.25 m
    frozen: false
  design_wind: 5 m/s
  max_mach: 0.8
simulation:
  model: 2dof
  integrator: rk4
  step: 0.01 s
  tolerance: 1e-08
  max_time: 300 s
  output_interval: 0.05 s
