# Benchmarks: executables that print figures (never part of the test suite).
add_executable(sph_throughput sph_throughput.cpp)
target_link_libraries(sph_throughput PRIVATE solver)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
get_target_property(_solver_opts solver COMPILE_OPTIONS)
string(REPLACE ";" " " _solver_opts "${_solver_opts}")
set(_flags "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}}, solver ${_solver_opts}, OpenMP ${OpenMP_CXX_FOUND}")
target_compile_definitions(sph_throughput PRIVATE "SLOSH_BUILD_FLAGS=\"${_flags}\"")

# The multimodal tank: case-1 sweep time and cost against error (issue 3 section 6).
add_executable(multimodal_bench multimodal_bench.cpp)
target_link_libraries(multimodal_bench PRIVATE shipdynamics multimodal)
target_compile_definitions(multimodal_bench PRIVATE SLOSH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Coupled SPH runs: wall time and roll-amplitude error over resolutions and settings (issue 5 section 5).
add_executable(sph_coupled_bench sph_coupled_bench.cpp)
target_link_libraries(sph_coupled_bench PRIVATE shipdynamics solver)
target_compile_definitions(sph_coupled_bench PRIVATE "SLOSH_BUILD_FLAGS=\"${_flags}\"")

# Bitwise fingerprint of short runs of every SPH variant (checks that a refactoring changed no result).
add_executable(sph_fingerprint sph_fingerprint.cpp)
target_link_libraries(sph_fingerprint PRIVATE solver)

# What iterating the coupling buys with a heavy lagged liquid inertia (docs/tank-interface.md).
add_executable(coupling_stability coupling_stability.cpp)
target_link_libraries(coupling_stability PRIVATE shipdynamics)
target_compile_definitions(coupling_stability PRIVATE SLOSH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The steady state by shooting and by extrapolation against the 30-period protocol (issue 14).
add_executable(steady_state_bench steady_state_bench.cpp)
target_link_libraries(steady_state_bench PRIVATE shipdynamics multimodal solver)

# The shallow-water tank: case-2 sweep time on one thread and grid convergence (issue 11).
add_executable(shallow_water_bench shallow_water_bench.cpp)
target_link_libraries(shallow_water_bench PRIVATE shipdynamics shallowwater)
target_compile_definitions(shallow_water_bench PRIVATE SLOSH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The Cummins roll equation: 1000 roll periods of the ballast barge and of case 1 in an irregular sea (issue 13).
add_executable(cummins_bench cummins_bench.cpp)
target_link_libraries(cummins_bench PRIVATE shipdynamics multimodal)
target_compile_definitions(cummins_bench PRIVATE SLOSH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Still water with the equilibrium start: a scene's SPH tank at rest (issue 16 item 4).
add_executable(sph_still_water sph_still_water.cpp)
target_link_libraries(sph_still_water PRIVATE solver)

# Dam break: surge front against Koshizuka & Oka (1996) (validation/README.md "Dam break").
add_executable(sph_dambreak sph_dambreak.cpp)
target_link_libraries(sph_dambreak PRIVATE solver)
