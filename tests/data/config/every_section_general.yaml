# The general form of the airframe and the other branches of the weather keys (schema
# round-trip test; every_section.yaml has the simple form).
name: "every section, general form"
site:
  altitude: 345 m
  atmosphere: {file: ../atmosphere/oun_20110522_12z.txt}
rail: {length: 6 m, elevation: 85 deg, azimuth: 10 deg}
wind:
  model: profile
  file: ../atmosphere/shear_profile.csv
  turbulence: {intensity: moderate}
rocket:
  body:
    - tube: {name: forward body, length: 0.8 m, diameter: 8 in, wall: {thickness: 3 mm, density: 1850}}
    - transition: {name: shoulder, length: 0.15 m, aft_diameter: 6 in, mass: 0.6 kg}
    - tube: {name: aft body, length: 1.3 m}
    - transition: {name: boattail, length: 0.1 m, aft_diameter: 5 in}
  roughness: 30 um
  nose: {shape: haack, length: 0.7 m, parameter: 0.2, wall: {thickness: 2.5 mm, density: 1900}}
  fin_sets:
    - name: main fins
      shape: trapezoidal
      count: 4
      root_chord: 0.25 m
      tip_chord: 0.08 m
      span: 0.14 m
      sweep_length: 0.1 m
      thickness: 5 mm
      position: aft
      density: 1850
    - name: canards
      shape: elliptical
      count: 3
      root_chord: 0.1 m
      span: 0.06 m
      thickness: 3 mm
      position: 0.9 m
      cant: 2 deg
      mass: 0.15 kg
  launch_lug: {fore: 1.9 m, aft: 2.2 m, diameter: 1 in}
  mass:
    walls: {body: {thickness: 2 mm, density: 1850}}
    components:
      - {name: payload, role: payload, mass: 4 kg, shape: cylinder, position: 0.9 m, length: 0.3 m, diameter: 15 cm}
    cg: {empty: 1.6 m}
motor:
  file: ../../../examples/motors/Cesaroni_4895L1395-P.eng
aerodynamics:
  cd: build-up
recovery:
  parachutes:
    - {name: main, cd_area: 8 m^2}
simulation: {model: 6dof, integrator: dopri, to_landing: true}
