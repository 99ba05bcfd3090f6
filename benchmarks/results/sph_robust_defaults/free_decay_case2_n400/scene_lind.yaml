environment: {density: 1000, gravity: 9.81}
tank:
  model: sph
  breadth: 0.333
  length: 0.05
  depth: 0.056
  height: 0.098
  bottom_z: -0.028
  sph: {particles: 400, h_over_dx: 1.28, sound_speed: 10, viscosity: artificial, alpha: 0.01, kernel: wendland, walls: mdbc, density: delta, delta: 0.1, shifting: lind, out_of_band: repair, integrator: symplectic, courant: 0.2, initial_wave: 0.005}
forced: {omega: [6.6934740737], amplitude_deg: 1.0e-9, periods: 8, ramp_periods: 0}
