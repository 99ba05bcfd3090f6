environment:
  density: 1000
  gravity: 9.81
tank:
  model: sph
  breadth: 0.9
  height: 0.508
  length: 0.062
  depth: 0.093
  bottom_z: 0.0
  sph:
    particles: 1200
    sound_speed: 15
    viscosity: cleary
    kinematic_viscosity: 8.45e-05
    kernel: wendland
    walls: adami
    density: delta
    delta: 0.1
    shifting: none
    out_of_band: repair
    integrator: symplectic
    courant: 0.4
    moment_method: kinematic
forced:
  omega:
  - 2.8499657270002476
  amplitude_deg: 2.0
  periods: 200
  ramp_periods: 1
