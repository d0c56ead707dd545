# Bella Lui, EPFL Rocket Team, Kaltbrunn (CH), 22 February 2020: a real flight (measured apogee
# 458.97 m above the pad, tests/data/flights/bella_lui_2020/flight_data.csv).
#
# Inputs as the team's published simulation set-up gives them: the RocketPy validation case
# (RocketPy-Team/RocketPy, tests/acceptance/test_bella_lui_rocket.py, MIT licence, data shared
# by the team). RocketPy places parts relative to the dry CG, 1.542 m aft of the nose tip here
# (nose tip 1.3 + 0.242 m ahead of it): its fins at -0.75 m are 2.292 m aft of the tip, its
# tail at -1.0856 m 2.6276 m, its nozzle (the aft end) at -1.1356 m 2.6776 m, its rail
# buttons at +0.1 and -0.5 m 1.442 and 2.042 m.

name: bella-lui-2020

site:
  altitude: 407 m
  gravity: 9.81 m/s^2             # as the set-up
  latitude: 47.213476 deg
  longitude: 9.003336 deg
  # The day's reanalysis: the air about ISA, the wind growing little with height.

rail:
  length: 4.2 m                   # the rail; the travel follows from the aft button
  elevation: 89 deg
  azimuth: 45 deg

wind:
  speed: 1.3 m/s                  # the surface wind of the day
  from: 213 deg

rocket:
  nose: {shape: ogive, length: 0.242 m}
  body:
    - tube: {name: body, length: 2.3856 m, diameter: 0.156 m}     # to the tail at 2.6276 m
    - transition: {name: tail, length: 0.05 m, aft_diameter: 0.135 m}
  fin_sets:
    - shape: trapezoidal
      count: 3
      root_chord: 0.280 m
      tip_chord: 0.125 m
      span: 0.200 m
      sweep_length: 0.155 m
      # Not published; it enters only the drag build-up and the fins' own mass, neither of
      # which this design uses (the team's C_D table, the published masses).
      thickness: 5 mm
      position: 2.292 m
  rail_buttons: {fore: 1.442 m, aft: 2.042 m}
  mass:
    # RocketPy's set-up: the rocket without its motor, 17.227 kg at the dry CG with the
    # published moments, and the motor's dry part of 1 kg (motor.case); together the 18.227 kg
    # of the flight after burnout (the set-up notes "18.227 - 1").
    components:
      - {name: rocket without motor, role: structure, mass: 17.227 kg, shape: point,
         position: 1.542 m, roll_inertia: 0.064244 kg m^2, pitch_inertia: 0.78267 kg m^2}

motor:
  file: motors/AeroTech_K828FJ.eng
  # From the grain geometry of the set-up (3 grains); the file's header says 1.45 kg, which
  # is not this motor's propellant.
  propellant_mass: 0.824 kg
  case: {mass: 1 kg}               # the set-up's dry motor mass

aerodynamics:
  cd_file: bella_lui_2020_drag.csv
  interference: classical-barrowman   # as RocketPy (Barrowman)

recovery:
  parachutes:
    # C_D A = pi / 4 m^2; RocketPy opens it 1 s after apogee (its trigger's lag).
    - {name: drogue, cd_area: 0.785398 m^2, deploy: delay, delay: 1 s}

requirements:
  apogee: 459 m
  apogee_tolerance: 50 m
  static_margin_min: 1.5
  static_margin_max: 4

simulation:
  model: 6dof
  integrator: dopri
  tolerance: 1e-8
  to_landing: true
