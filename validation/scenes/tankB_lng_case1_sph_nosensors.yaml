# Tank B case 1 as data/scenes/tankB_lng_case1_sph.yaml (see there), without its wall-pressure
# sensors, which need wall particles: so that the still-water check can run it with every
# wall kind, the study's repulsive boundary particles included (validation/README.md,
# job tankB_still_water_repulsive_1200). Nothing else differs.
environment: {density: 1000, gravity: 9.81}
tank:
  model: sph
  breadth: 0.9
  height: 0.508
  length: 0.062
  depth: 0.093
  bottom_z: 0.0           # axis at the centre of the bottom
  sph:
    particles: 9300
    sound_speed: 15
    viscosity: cleary
    kinematic_viscosity: 8.45e-05
    kernel: wendland
    walls: adami   # mdbc is available; with the fitted gradient it rings in still water after ~20 s, not with mdbc_gradient: hydrostatic (docs/sph.md "Robust defaults")
    density: delta
    delta: 0.1
    shifting: none   # lind is available; off by default: docs/sph.md "Robust defaults"
    out_of_band: repair
    integrator: symplectic
    courant: 0.2
    moment_method: kinematic
forced:
  amplitude_deg: 4
  period_ratios: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5]   # T/T1
  periods: 30
  ramp_periods: 1
