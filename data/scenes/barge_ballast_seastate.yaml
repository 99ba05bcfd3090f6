# The ballast barge (docs/roll-model.md section 2) in a long-crested JONSWAP
# sea peaked at its natural roll period (w0 = 6.47 rad/s, T0 = 0.97 s), beam
# waves, the Cummins roll equation (README "Roll in irregular seas"). Hs 5 mm
# at model scale (the 2 m barge rolls about 40 rad per metre of wave
# amplitude at resonance): about 1 deg of roll std. 8 seeds of 600 s each
# after a 10 Tp ramp. `slosh compare` of this scene with the case-1 and case-2
# scenes rolls them all in this sea.
ship: ../ships/reference_barge.yaml
tank: {model: none}
hydro: {radiation: cummins}
seastate: {spectrum: jonswap, hs: 0.005, tp: 0.97, gamma: 3.3, duration: 600, seeds: 8, components: 300}
