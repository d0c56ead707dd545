# A second rocket for the design-loop tests (tests/test_optimize.cpp), unlike the built-in
# example in every part the optimizer touches: a 4-inch airframe with a tangent-ogive nose,
# four trapezoidal fins not flush with the aft end, a measured L-class curve (Cesaroni
# L1395, examples/motors, ThrustCurve.org data) to be designed by stretching its time axis
# (scaling: time keeps the thrust), the drag build-up, a ballast bay that absorbs empty-mass
# changes, and the Launch Canada rules. The layout is plausible, not a flown rocket.
name: second-rocket

site:
  altitude: 400 m
  temperature_offset: 10 K

rail:
  length: 6.1 m
  elevation: 85 deg
  friction: 0.2

wind:
  speed: 4 m/s
  heading: 90 deg

rocket:
  diameter: 102 mm
  length: 2.20 m
  nose:
    shape: ogive
    length: 0.45 m
  fins:
    shape: trapezoidal
    count: 4
    root_chord: 0.20 m
    tip_chord: 0.08 m
    span: 0.11 m
    sweep_length: 0.10 m
    thickness: 4 mm
    position: 1.90 m
  mass:
    empty: 13 kg
    adjust: ballast
    ballast_position: 1.70 m
    walls:
      nose: {thickness: 2.5 mm, density: 1850}
      body: {thickness: 2 mm, density: 1600}
    fin_density: 1850
    components:
      - {name: payload, role: payload, mass: 2.0 kg, shape: cylinder, position: 0.55 m, length: 0.25 m, diameter: 90 mm}
      - {name: recovery, mass: 1.1 kg, shape: cylinder, position: 0.80 m, length: 0.35 m, diameter: 95 mm}
      - {name: avionics, mass: 0.7 kg, shape: cylinder, position: 1.15 m, length: 0.15 m, diameter: 95 mm}
      - {name: motor mount, role: structure, mass: 0.6 kg, shape: tube, position: 1.50 m, length: 0.68 m, diameter: 80 mm}

motor:
  file: ../../../examples/motors/Cesaroni_4895L1395-P.eng
  scaling: time
  position: aft

aerodynamics:
  cd: build-up

requirements:
  preset: launch-canada
  apogee: 3048 m
  apogee_tolerance: 150 m
  max_mach: 0.95

optimization:
  objective: min-impulse
  solver: slsqp
  impulse: {min: 3000 N s, max: 8000 N s}
  empty_mass: {min: 8 kg, max: 18 kg}
  fin_size: {min: 0.06 m, max: 0.25 m}
