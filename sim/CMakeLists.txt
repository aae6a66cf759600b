# The physics: no file formats, no VTK, no CGAL.
add_library(fibresph_sim STATIC
  particles.cpp kernel.cpp neighbours.cpp rheology.cpp rheology_laws.cpp settings.cpp
  rheology/newtonian.cpp rheology/bingham.cpp rheology/herschel_bulkley.cpp rheology/casson.cpp
  strain_operator.cpp yield_formulations.cpp yield_formulation/regularised.cpp yield_formulation/augmented_lagrangian.cpp
  pair_means.cpp pair_mean/pair_strain.cpp pair_mean/particle_means.cpp pair_mean/midpoint.cpp
  pressure_schemes.cpp pressure_scheme/plain.cpp pressure_scheme/carried.cpp pressure_scheme/incremental.cpp
  wall_conditions.cpp wall_condition/no_slip.cpp wall_condition/free_slip.cpp wall_condition/navier_slip.cpp wall_condition/friction.cpp
  linear_solver.cpp linear_solver_cholmod.cpp linear_solver_krylov.cpp linear_solver_hypre.cpp
  kinematics.cpp fibres.cpp fibre_constraints.cpp fibre_constraint/projection.cpp fibre_constraint/penalty.cpp rigid_inclusions.cpp fibre_wall_contact.cpp wall_clearance.cpp viscosity.cpp pressure.cpp volume_correction.cpp enclosed_voids.cpp shifting.cpp stepper.cpp guards.cpp simulation.cpp)
target_include_directories(fibresph_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fibresph_sim PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE SuiteSparse::SuiteSparse Hypre::Hypre)
