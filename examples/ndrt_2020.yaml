# Notre Dame Rocket Team, Three Oaks MI (US), 23 February 2020: a real flight with a diameter
# transition (measured apogee 4320 ft = 1316.7 m above the pad, tests/data/flights/ndrt_2020/
# flight_data.csv).
#
# Inputs as the team's published simulation set-up gives them (the RocketPy validation case
# RocketPy-Team/RocketPy tests/acceptance/test_ndrt_2020_rocket.py, MIT licence, and the
# positions from the nose tip of caliber's flight notes). The overall length is not given:
# the fins' trailing edges are taken flush with the aft end (3.050 + 0.152 m).

name: ndrt-2020

site:
  altitude: 206 m
  gravity: 9.81 m/s^2
  latitude: 41.775447 deg
  longitude: -86.572467 deg

rail:
  # The 3.353 m rail gives 1.46 m of button travel; without the buttons' positions the
  # travel is given as the rail's length.
  length: 1.46 m
  elevation: 90 deg
  azimuth: 181 deg                 # the set-up's heading

wind:
  # 5.7 m/s from 208 deg at the surface, about 15 m/s aloft (the day's reanalysis): a power
  # law through both, 15 = 5.7 (1300 m / 10 m)^a, a = 0.2.
  model: power-law
  speed: 5.7 m/s
  reference_height: 10 m
  exponent: 0.2
  from: 208 deg

rocket:
  nose: {shape: ogive, length: 0.610 m}
  body:
    - tube: {name: forward body, length: 0.590 m, diameter: 0.203 m}
    - transition: {name: shoulder, length: 0.127 m, aft_diameter: 0.155 m}
    - tube: {name: aft body, length: 1.875 m}
  fin_sets:
    - shape: trapezoidal
      count: 4
      root_chord: 0.152 m
      tip_chord: 0.076 m
      span: 0.165 m
      sweep_length: 0.038 m
      # Not published; it enters only the drag build-up and the fins' own mass, neither of
      # which this design uses (constant C_D, the published masses).
      thickness: 5 mm
      position: 3.050 m
  mass:
    empty: 20.846 kg              # 18.998 kg without the motor, with its 1.848 kg case
    cg: {loaded: 1.623 m, empty: 1.454 m}
    inertia:
      empty: {roll: 0.1598 kg m^2, pitch: 78.42 kg m^2, yaw: 78.42 kg m^2}

motor:
  file: motors/Cesaroni_4895L1395-P.eng   # 2.475 kg of propellant, 4.323 kg loaded

aerodynamics:
  cd: 0.44
  interference: classical-barrowman

recovery:
  parachutes:
    - {name: drogue, cd_area: 0.438 m^2, deploy: delay, delay: 1 s}   # 1 s after apogee
    - {name: main, cd_area: 16.05 m^2, deploy: altitude, altitude: 550 ft}

requirements:
  apogee: 4444 ft                  # the team's official target
  apogee_tolerance: 200 ft
  static_margin_min: 2
  static_margin_max: 5

simulation:
  model: 6dof
  integrator: dopri
  tolerance: 1e-8
  to_landing: true
