# As tankB_case1_pressure_1200.yaml, with the sensor signal low-passed (first-order
# lag, time constant 5 ms; solver/SensorFilter.hpp) before its peaks and impulses.
environment: {density: 1000, gravity: 9.81}
tank:
  model: sph
  breadth: 0.9
  height: 0.508
  length: 0.062
  depth: 0.093
  bottom_z: 0.0           # axis at the centre of the bottom
  sph:
    particles: 1200
    kernel: gaussian
    walls: ghost
    density: mls
    mls_interval: 20
    integrator: rk4
    courant: 2.0
    sound_speed: 15
    viscosity: cleary
    kinematic_viscosity: 8.45e-05
    tensile_correction: true
    tensile_form: simplified
    xsph: false
    moment_method: kinematic
    sensor_length: 0.0209
    sensors_left: [0.093]
    sensor_time_constant: 0.005
forced:
  amplitude_deg: 4
  period_ratios: [1.1, 1.0, 0.9]   # T/T1: cases 1A, 1B, 1C
  periods: 12
  ramp_periods: 1
