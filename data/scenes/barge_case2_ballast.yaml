# The ballast condition (M_fl = 0) in the waves of the case-2 runs: steepness
# 7.35e-3, ramped over the first 10 wave periods, 30 periods per frequency. The
# reference for the roll reduction 1 - phi_tank / phi_ballast of case 2.
ship: ../ships/reference_barge.yaml
tank: {model: none}
waves: {steepness: 7.35e-3, ramp_periods: 10}
sweep:
  omega: [4.61, 4.99, 5.37, 5.76, 6.14, 6.52, 6.91, 7.29, 7.68, 8.06, 8.44, 8.83, 9.21]
  periods: 30
