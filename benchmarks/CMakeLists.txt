# Benchmarks: executables that print figures (never part of the test suite).
add_executable(multimodal_bench multimodal_bench.cpp)
target_link_libraries(multimodal_bench PRIVATE shipdynamics multimodal)
target_compile_definitions(multimodal_bench PRIVATE SLOSH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
