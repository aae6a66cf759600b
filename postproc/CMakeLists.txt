# Derived answers from runs: reference solutions to compare against, fronts, casting metrics.
add_library(fibresph_postproc STATIC poiseuille_reference.cpp surge_front.cpp casting_metrics.cpp mesh_wall_metrics.cpp)
target_include_directories(fibresph_postproc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fibresph_postproc PUBLIC Eigen3::Eigen fibresph_geometry)
