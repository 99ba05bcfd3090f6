# Dam break (validation/README.md "Dam break"): a water column a = 1 m wide
# and 2 m high at the left end of a closed tank 4 m long and 3 m high, held
# at rest (no roll), released at t = 0 as by a gate removed at once: no
# settling phase (the column starts hydrostatic, sph.initial_liquid's
# equilibrium start). Surge front against Koshizuka & Oka (1996),
# validation/data/dambreak_front_koshizuka_oka_1996.csv; run by
# build/benchmarks/sph_dambreak (validation/jobs.txt, jobs dambreak_*).
# The robust settings of issue 16 (Wendland kernel, delta-SPH, symplectic
# integrator); c_s = 10 sqrt(2 g H) = 63 m/s, about 10 times the fastest flow.
environment: {density: 1000, gravity: 9.81}
tank:
  model: sph
  breadth: 4.0     # the tank's length in the experiment (y across the 2-D tank)
  height: 3.0
  length: 1.0      # per metre of width
  sph:
    initial_liquid: {box: [-2.0, -1.0, 0.0, 2.0]}
    spacing: 0.02
    kernel: wendland
    walls: mdbc
    density: delta
    integrator: symplectic
    sound_speed: 63
    viscosity: artificial
    alpha: 0.02
    coupling_interval: 0.005
