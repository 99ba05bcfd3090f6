find_package(Catch2 2 REQUIRED)
include(Catch)
add_executable(slosh_tests
  test_main.cpp
  test_scene_section.cpp
  sph/test_sph_kernels.cpp
  sph/test_sph_hydrostatic.cpp
  sph/test_sph_sloshing.cpp
  sph/test_sph_robustness.cpp
  sph/test_sph_scenes.cpp
)
target_link_libraries(slosh_tests PRIVATE shipdynamics multimodal solver Catch2::Catch2)
target_compile_definitions(slosh_tests PRIVATE SLOSH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(slosh_tests)
