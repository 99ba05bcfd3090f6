# Thin command-line front ends; no physics lives here.
add_library(slosh_app STATIC
  Args.cpp
  BenchCommand.cpp
  CompareCommand.cpp
  CompareSeaState.cpp
  DesignCommand.cpp
  ErrorHandling.cpp
  ForcedCommand.cpp
  HydroCommand.cpp
  OutputFolder.cpp
  MergeCommand.cpp
  ResultFiles.cpp
  ResultTables.cpp
  RunCommand.cpp
  SeaStateCommand.cpp
  SeaStateTasks.cpp
  Signals.cpp
  Shard.cpp
  SweepCommand.cpp
  TankRegistry.cpp
)
target_link_libraries(slosh_app PUBLIC shipdynamics multimodal solver shallowwater ${HDF5_C_LIBRARIES})
target_include_directories(slosh_app PUBLIC ${HDF5_C_INCLUDE_DIRS})

add_executable(slosh main.cpp)
target_link_libraries(slosh PRIVATE slosh_app)

# The version and commit a shard records (apps/Shard.cpp): the commit is
# read at every build, the header rewritten only when it changes.
add_custom_target(slosh_commit_header
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/slosh_commit.h
          -P ${PROJECT_SOURCE_DIR}/cmake/commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/slosh_commit.h)
add_dependencies(slosh_app slosh_commit_header)
target_include_directories(slosh_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_property(SOURCE Shard.cpp APPEND PROPERTY COMPILE_DEFINITIONS SLOSH_VERSION="${PROJECT_VERSION}")
if(SLOSH_HAVE_MPI)
  set_property(SOURCE Shard.cpp APPEND PROPERTY COMPILE_DEFINITIONS SLOSH_HAVE_MPI)
  target_link_libraries(slosh_app PUBLIC slosh_taskfarm)
endif()
