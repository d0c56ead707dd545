# The geometry of Missile DATCOM's Skyward deck (for005.reconstructed_from_for006_echo.dat
# beside this file), for `caliber aero --compare-datcom for006.dat`. Only the geometry, the
# site altitude (the deck's ALT = 0) and the moment reference (the deck's XCG) come from the
# deck; mass, motor and rail are the example's (they do not enter the aerodynamics).
#
# Every number may carry a unit ("5 in", "10000 ft", "10 lb", "83 deg"); a plain number is
# in the unit shown in the comment. Values are converted to SI once, when the file is read.
# Unknown keys, missing values and out-of-range values are errors that name the line.

name: skyward-datcom

site:
  altitude: 0 m                 # the deck's ALT
  temperature_offset: 0 K       # ISA + offset; hot day > 0   [K]   (optional, default 0)
  gravity: 9.80665 m/s^2        # constant gravity            [m/s^2] (optional, default g0)

rail:
  length: 5.48 m                # travel along the rail until the rocket is free
  elevation: 83 deg             # rail angle above the horizon   [deg]
  friction: 0.5                 # dynamic friction coefficient of the rail guides (optional, default 0)

wind:
  speed: 5 m/s                  # constant, parallel to the ground   [m/s]
  heading: 90 deg               # direction it blows toward, from the rail's direction; 90 = to the right [deg]

rocket:
  diameter: 0.15 m              # DNOSE = DCENTR
  length: 2.8 m                 # LNOSE + LCENTR
  roughness: 0 um               # the deck gives no roughness: a smooth wall
  # boattail: {length: 0.1 m, aft_diameter: 0.1 m}   # optional conical boattail at the aft end
  nose:
    shape: von-karman           # TNOSE = KARMAN
    length: 0.3 m               # LNOSE
  fins:
    shape: trapezoidal
    root_chord: 0.3 m           # CHORD(1)
    tip_chord: 0.15 m           # CHORD(2)
    span: 0.15 m                # SSPAN(2) - SSPAN(1)
    sweep_length: 0.15 m        # XLE(2) - XLE(1)
    count: 3                    # NPANEL, PHIF = 0, 120, 240
    thickness: 3 mm             # 2 ZUPPER CHORD at both stations (HEX section)
    edges: rounded              # LER = 3 mm: a leading edge as round as the plate is thick
    position: 2.5 m             # XLE(1)
  mass:
    empty: 21.9 kg              # everything but the propellant, payload included   [kg]
    cg:                         # aft of the nose tip   [m]
      loaded: 1.61 m            # at ignition
      empty: 1.50 m             # at burnout
    inertia:                    # principal moments about the CG   [kg m^2]
      loaded: {roll: 0.079, pitch: 10.743, yaw: 10.743}
      empty: {roll: 0.066, pitch: 8.93, yaw: 8.93}

motor:                          # constant thrust: two of thrust, burn_time, total_impulse;
  thrust: 1706 N                # one of propellant_mass, isp.
  burn_time: 4.6 s              # (or: file: some.eng, a RASP thrust curve; optional
  isp: 112 s                    #  total_impulse scales it, scaling: thrust | time)
  nozzle_exit_diameter: 0 m     # fills part of the base while burning (less base drag; optional, 0)

aerodynamics:
  cd: build-up                  # caliber's drag build-up
  interference: slender-body    # fin-body interference: slender-body (NACA 1307) | classical-barrowman
  moment_reference: 1.8 m       # XCG
  # tables: aero_tables.csv     # 17 tables for the 6DOF from 'caliber aero' (optional: computed)
  # grid: {alpha_points: 20, alpha_max: 20 deg, beta_points: 30, beta_max: 20 deg,
  #        mach: [0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8]}   # the framework's table grid

requirements:
  apogee: 3000 m                # target apogee above the launch site   [m]
  apogee_tolerance: 100 m       # the band is apogee +- tolerance   [m]
  static_margin_min: 1          # over the whole ascent   [calibers]
  static_margin_max: 2          # [calibers]
  max_mach: 0.8                 # the aerodynamic tables stop at 0.8
  # min_rail_exit_speed: 20 m/s
  # max_acceleration: 15 g
  payload_mass: 4.5 kg          # carried payload (part of the empty mass)   [kg]

optimization:                   # caliber optimize / derive (optional section)
  objective: min-impulse        # min-impulse | min-liftoff-mass | robust
  solver: slsqp                 # slsqp | cobyla | multistart | ipopt
  impulse: {min: 4000 N s, max: 12000 N s}
  empty_mass: {min: 18 kg, max: 26 kg}
  fin_size: {min: 0.06 m, max: 0.25 m}     # add frozen: true to keep a variable at its value
  design_wind: 5 m/s            # cross wind of the launch-wind check reported at the design

simulation:
  model: 2dof                   # 2dof (point mass) | 6dof (rigid body)
  integrator: rk4               # rk4 (fixed step) | dopri (adaptive Dormand-Prince 5(4)) | ab2 (Adams-Bashforth 2)
  step: 0.01 s                  # rk4 step; dopri's first step   [s]
  tolerance: 1e-8               # dopri's relative error tolerance per step
  max_time: 300 s               # give up if apogee is not reached by then   [s]
  output_interval: 0.05 s       # spacing of trajectory rows   [s]
