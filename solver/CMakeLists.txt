# The embedded 2-D SPH tank solver (sph.md), implementing the tank-moment
# interface of shipdynamics/TankModel.hpp.
add_library(solver INTERFACE)
target_include_directories(solver INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(solver INTERFACE shipdynamics)
