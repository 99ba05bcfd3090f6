# The ship: roll equation, hydrodynamic table, GZ, waves, ramps, the coupled
# time integration, and the tank-moment interface every tank implements.
add_library(shipdynamics
  CoupledRoll.cpp
  CycleStatistics.cpp
  ForcedRoll.cpp
  GzCurve.cpp
  History.cpp
  HydroTable.cpp
  IrregularWave.cpp
  OdeSolver.cpp
  PeriodicOrbit.cpp
  RadiationStateSpace.cpp
  RollEquation.cpp
  Scene.cpp
  SeaState.cpp
  SceneSection.cpp
  Ship.cpp
  SpectralEstimate.cpp
  SteadyState.cpp
  Sweep.cpp
  SweepRecord.cpp
  TankCoupling.cpp
  TankModel.cpp
  WaveSpectrum.cpp
  bem/BemData.cpp
  bem/BemReader.cpp
  bem/BemioReader.cpp
  bem/CapytaineReader.cpp
  bem/ShipHydro.cpp
  bem/WamitReader.cpp
)
target_include_directories(shipdynamics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shipdynamics PUBLIC
  Eigen3::Eigen yaml-cpp GSL::gsl
  SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunnonlinsolfixedpoint_shared)
find_package(Threads REQUIRED)
target_link_libraries(shipdynamics PUBLIC Threads::Threads)
# BEM import: Capytaine NetCDF-3/4 through netCDF-C, WEC-Sim BEMIO through HDF5.
target_link_libraries(shipdynamics PUBLIC netCDF::netcdf ${HDF5_C_LIBRARIES})
target_include_directories(shipdynamics PUBLIC ${HDF5_C_INCLUDE_DIRS})

# The MPI task farm, a library of its own so that only it is compiled with
# MPI's flags (found by the top-level CMakeLists.txt, SLOSH_MPI).
if(SLOSH_HAVE_MPI)
  add_library(slosh_taskfarm STATIC TaskFarm.cpp)
  target_link_libraries(slosh_taskfarm PUBLIC shipdynamics PRIVATE MPI::MPI_CXX)
endif()
