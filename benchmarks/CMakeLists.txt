# Benchmarks print figures; they are not tests.
add_executable(sph_throughput sph_throughput.cpp)
target_link_libraries(sph_throughput PRIVATE solver)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
get_target_property(_solver_opts solver COMPILE_OPTIONS)
string(REPLACE ";" " " _solver_opts "${_solver_opts}")
set(_flags "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}}, solver ${_solver_opts}, OpenMP ${OpenMP_CXX_FOUND}")
target_compile_definitions(sph_throughput PRIVATE "SLOSH_BUILD_FLAGS=\"${_flags}\"")
