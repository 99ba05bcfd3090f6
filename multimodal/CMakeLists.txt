# The Faltinsen-type multimodal tank (multimodal.md), implementing the
# tank-moment interface of shipdynamics/TankModel.hpp.
add_library(multimodal INTERFACE)
target_include_directories(multimodal INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(multimodal INTERFACE shipdynamics)
