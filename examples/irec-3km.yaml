# caliber design file: the reference rocket of the IREC 3 km flight-mechanics framework
# (docs/models.md, "Full flight" inputs). Copy it and change what differs on your rocket.
#
# Every number may carry a unit ("5 in", "10000 ft", "10 lb", "83 deg"); a plain number is
# in the unit shown in the comment. Values are converted to SI once, when the file is read.
# Unknown keys, missing values and out-of-range values are errors that name the line.

name: irec-3km

site:
  altitude: 1305.1 m            # launch site above mean sea level (Green River, Utah)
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
  diameter: 5 in                # body tube outer diameter (the reference length)   [m]
  length: 2.38 m                # nose tip to aft end   [m]
  roughness: 20 um              # surface roughness for skin friction (optional, default 20 um: smooth paint)
  # boattail: {length: 0.1 m, aft_diameter: 0.1 m}   # optional conical boattail at the aft end
  nose:
    shape: ellipsoid            # conical | ogive | secant-ogive | ellipsoid | von-karman | lv-haack | haack | power | parabolic
    length: 0.254 m             # fineness ratio 2
  fins:
    shape: clipped-delta        # root 2D, tip D, span D, 45 deg leading-edge sweep; or trapezoidal
    size: 0.125 m               # D   [m]
    count: 3
    thickness: 5 mm             # flat plate   [m]
    edges: rounded              # square | rounded | airfoil (pressure drag of the edges; optional, rounded)
    position: aft               # root leading edge aft of the nose tip [m], or 'aft' (flush with the aft end)
  mass:                         # the dry rocket as parts, so that the design moves its masses
    empty: 21.9 kg              # everything but the propellant, payload and motor case included [kg];
                                # the structure parts are scaled to it (adjust: structure)
    walls:                      # the airframe as shells over its outer shape (fibreglass/G10)
      nose: {thickness: 3 mm, density: 1850}      # [kg/m^3]
      body: {thickness: 1.3 mm, density: 1850}
    fin_density: 1850           # fins from their planform and thickness   [kg/m^3]
    components:                 # position: fore end aft of the nose tip (a point: its CG)
      - {name: payload, role: payload, mass: 4.5 kg, shape: cylinder, position: 0.464 m, length: 0.34 m, diameter: 80 mm}
      - {name: recovery, mass: 1.21 kg, shape: cylinder, position: 0.80 m, length: 0.40 m, diameter: 110 mm}
      - {name: avionics, mass: 1.0 kg, shape: cylinder, position: 1.20 m, length: 0.20 m, diameter: 115 mm}
      - {name: motor mount, role: structure, mass: 0.8 kg, shape: hollow-cylinder, position: 1.48 m, length: 0.90 m, diameter: 121 mm, inner_diameter: 114 mm}
    # This breakdown gives the framework's published values at the nominal design (tests/
    # test_mass.cpp): CG 1.61 -> 1.50 m, roll 0.079 -> 0.066, pitch 8.93 kg m^2 empty and
    # 10.743 about the empty CG loaded (10.39 about the loaded CG). The framework's own
    # values instead, fixed whatever the design (the optimizer's variables then move no CG):
    # cg: {loaded: 1.61 m, empty: 1.50 m}
    # inertia:
    #   loaded: {roll: 0.079, pitch: 10.743, yaw: 10.743}
    #   empty: {roll: 0.066, pitch: 8.93, yaw: 8.93}

motor:                          # constant thrust: two of thrust, burn_time, total_impulse;
  thrust: 1706 N                # one of propellant_mass, isp.
  burn_time: 4.6 s              # (or: file: some.eng, a RASP thrust curve; optional
  isp: 112 s                    #  total_impulse scales it, scaling: thrust | time)
  nozzle_exit_diameter: 0 m     # fills part of the base while burning (less base drag; optional, 0)
  case: {length: 0.90 m, diameter: 114 mm}   # the dry motor at the aft end (mass: structural_ratio)
  structural_ratio: 0.6116      # case / (case + propellant) of the motor to be designed: 11.25 kg
                                # for the nominal 7.14 kg of propellant; the case follows the impulse
  grain: {outer_diameter: 102 mm, core_diameter: 64 mm, length: 0.80 m, aft_offset: 33 mm}
                                # burns radially; grows forward with the propellant

aerodynamics:
  cd: 0.3                       # constant zero-lift drag coefficient (framework baseline), or
                                # 'build-up' (caliber's drag model), or instead cd_file: a C_D(Mach) CSV
  interference: slender-body    # fin-body interference: slender-body (NACA 1307) | classical-barrowman
  # moment_reference: 1.5 m     # the tables' moment centre (optional, default the empty CG)
  # tables: aero_tables.csv     # 17 tables for the 6DOF from 'caliber aero' (optional: computed)
  # grid: {alpha_points: 20, alpha_max: 20 deg, beta_points: 30, beta_max: 20 deg,
  #        mach: [0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8]}   # the framework's table grid
  #        (default Mach axis: 0.05 to 1.2 x requirements.max_mach, at least Mach 2)

requirements:
  preset: framework             # framework (1-2 cal) | spaceport-america-cup | launch-canada | none
  apogee: 3000 m                # target apogee above the launch site   [m]
  apogee_tolerance: 100 m       # the band is apogee +- tolerance   [m]
  # static_margin_min: 1        # over the ascent, rail exit to apogee, alpha -> 0   [calibers]
  # static_margin_max: 2        #   (given here, they override the preset's)
  # min_launch_wind: 5 m/s      # require the launch-wind limit (the margin at rail exit in that
                                #   cross wind >= launch_wind_margin); absent: only reported
  max_mach: 0.8                 # at most 3; the default tables reach 1.2 x this (at least Mach 2)
  # min_rail_exit_speed: 20 m/s
  # max_acceleration: 15 g
  # min_thrust_to_weight: 5
  min_probability: 0.9          # of meeting every requirement in the Monte Carlo check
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
