# Derived answers from runs: reference solutions to compare against, fronts, statistics.
add_library(fibresph_postproc STATIC poiseuille_reference.cpp)
target_include_directories(fibresph_postproc PUBLIC ${PROJECT_SOURCE_DIR})
