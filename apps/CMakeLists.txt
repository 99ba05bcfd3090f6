# Thin command-line front ends; no physics lives here.
add_executable(slosh
  main.cpp
)
target_link_libraries(slosh PRIVATE shipdynamics multimodal solver)
