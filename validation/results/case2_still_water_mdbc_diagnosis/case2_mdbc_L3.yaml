ship: ../ships/reference_barge.yaml
sweep:
  omega:
  - 4.61
  - 4.99
  - 5.37
  - 5.76
  - 6.14
  - 6.52
  - 6.91
  - 7.29
  - 7.68
  - 8.06
  - 8.44
  - 8.83
  - 9.21
  periods: 30
tank:
  breadth: 0.333
  depth: 0.056
  height: 0.098
  length: 0.05
  model: sph
  sph:
    alpha: 0.01
    boundary_layers: 3
    courant: 0.2
    delta: 0.1
    density: delta
    h_over_dx: 1.28
    integrator: symplectic
    kernel: wendland
    moment_method: kinematic
    out_of_band: repair
    particles: 3384
    shifting: none
    sound_speed: 10
    viscosity: artificial
    walls: mdbc
waves:
  ramp_periods: 10
  steepness: 0.00735
