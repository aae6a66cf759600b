include(GoogleTest)

# One executable per room; the physics benchmarks of ../shared/reference/VALIDATION.md carry the label "validation",
# those of them named in LONG (gtest filter patterns) "validation_long" instead (one label: ctest's
# -L and -LE take regular expressions, so -L validation runs both and -LE long leaves these out).
function(fibresph_test name)
  cmake_parse_arguments(T "" "LABEL;FIXTURE;FIXTURE_SETUP" "SOURCES;LIBS;LONG" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE FIBRESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             FIBRESPH_BINARY="$<TARGET_FILE:fibresph>")
  set(labels unit)
  if(T_LABEL)
    set(labels ${T_LABEL})
  endif()
  if(T_FIXTURE)
    # A run folder made once by the tests FIXTURE_SETUP names (a gtest filter) and read by the
    # others, in FIBRESPH_${FIXTURE} (support/casting_run.hpp). These processes run no simulation
    # themselves (the runs they start are given --threads 1), so the environment holds this one
    # entry: gtest_discover_tests splits a list of two.
    string(TOUPPER "FIBRESPH_${T_FIXTURE}" variable)
    set(environment ENVIRONMENT "${variable}=${CMAKE_CURRENT_BINARY_DIR}/${T_FIXTURE}")
    gtest_discover_tests(${name} TEST_FILTER "${T_FIXTURE_SETUP}"
                         PROPERTIES LABELS "${labels}" ${environment} FIXTURES_SETUP ${T_FIXTURE} DISCOVERY_TIMEOUT 60)
    gtest_discover_tests(${name} TEST_FILTER "-${T_FIXTURE_SETUP}"
                         PROPERTIES LABELS "${labels}" ${environment} FIXTURES_REQUIRED ${T_FIXTURE} DISCOVERY_TIMEOUT 60)
    return()
  endif()
  # One OpenMP thread per test: ctest runs tests side by side, and oversubscribed OpenMP threads
  # spin-wait each other into a several-fold slowdown.
  set(properties ENVIRONMENT "OMP_NUM_THREADS=1")
  if(T_LONG)
    list(JOIN T_LONG ":" long_filter)
    gtest_discover_tests(${name} TEST_FILTER "-${long_filter}" PROPERTIES LABELS "${labels}" ${properties} DISCOVERY_TIMEOUT 60)
    gtest_discover_tests(${name} TEST_FILTER "${long_filter}" PROPERTIES LABELS "${labels}_long" ${properties} DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" ${properties} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# The longest validation runs (17 runs, 0.5-5.5 min each, 35 min of one core in all; docs/validation.md,
# "Test cost"), which CI leaves out (.ci/run) to keep within its time: the hard cases with the
# paper's pressure scheme, and with the scenes' those with fibres at 10 % by volume, the 300 mm drop
# and the outlet 3 r0 wide; the 3D tank held for t sqrt(g/H) = 50; the 3D mesh-mould fill; the penalty
# fibres' Jeffery orbit and cut-out casting; the block at the stiffest regularisation; the slump on
# its lubrication deposit. ctest -L long runs them; ./scripts/test.sh runs every test.
set(long_validation "PaperScheme/HardCases.*" "Casting/HardCases.*/fibres_at_10_percent" "Casting/HardCases.*/drop_300_mm"
                    "Casting/HardCases.*/outlet_3_r0_wide" "HydrostaticTank.StaysAtRest3D"
                    "CastingFill3D.MixFillsAMeshMouldWithoutLeaking" "Constraint/FibreCouette.*/penalty"
                    "PenaltyConstraint.HoldsEveryFibreThroughTheCoarseCutOutCasting"
                    "Regularisation/StiffBlock.StaysAtRest/m1e7" "Slump.StopsOnTheLubricationDeposit")

fibresph_test(test_sim SOURCES sim/test_linear_solver.cpp sim/test_kernel.cpp sim/test_neighbours.cpp sim/test_rheology.cpp sim/test_rest_criterion.cpp sim/test_fibres.cpp sim/test_wall_clearance.cpp sim/test_time_step.cpp sim/test_enclosed_voids.cpp sim/test_particles.cpp sim/test_kernel_correction.cpp sim/test_walls.cpp sim/test_pair_mean.cpp sim/test_viscous_predictor.cpp sim/test_strain_operator.cpp sim/test_pressure_projection.cpp sim/test_rigid_inclusions.cpp sim/test_free_surface.cpp sim/test_laplacian_stencil.cpp sim/test_named_values.cpp sim/test_spray.cpp sim/test_flow_speeds.cpp LIBS fibresph_sim)
fibresph_test(test_geometry SOURCES geometry/test_solid_2d.cpp geometry/test_solid_3d.cpp geometry/test_casting.cpp geometry/test_fibre_seeding.cpp geometry/test_inclusion_seeding.cpp
              geometry/test_box_wall_seeding.cpp LIBS fibresph_postproc)
fibresph_test(test_io SOURCES io/test_scene.cpp io/test_casting_scene.cpp io/test_mesh_scene.cpp io/test_vtk_writers.cpp io/test_command_line.cpp io/test_checkpoint.cpp io/test_scene_fuzz.cpp
              LIBS fibresph_io ${VTK_LIBRARIES})
add_dependencies(test_io fibresph)
fibresph_test(test_validation LABEL validation
              SOURCES validation/test_poiseuille.cpp validation/test_hydrostatic.cpp validation/test_dam_break.cpp
                      validation/test_stiff_block.cpp validation/test_arrest.cpp validation/test_casting_fill.cpp
                      validation/test_fibre_couette.cpp validation/test_hard_cases.cpp validation/test_determinism.cpp validation/test_spill.cpp
                      validation/test_heavy_inclusion.cpp validation/test_exact_yield.cpp
              LIBS fibresph_io fibresph_postproc LONG ${long_validation})
fibresph_test(test_postproc SOURCES postproc/test_orientation_field.cpp postproc/test_fibre_statistics.cpp
                                     postproc/test_scene_metrics.cpp postproc/test_run_description.cpp
              LIBS fibresph_render ${VTK_LIBRARIES})
# The tests that read a finished run folder: render, report, resume. They share one coarse casting
# run, made once per ctest invocation by CastingRun.* (a ctest fixture) instead of once per test.
fibresph_test(test_runs SOURCES io/test_casting_run.cpp io/test_resume.cpp postproc/test_render_report.cpp
              LIBS fibresph_render fibresph_io ${VTK_LIBRARIES} FIXTURE casting_run FIXTURE_SETUP "CastingRun.*")
add_dependencies(test_runs fibresph)

# The benchmark suite at its smallest size: it runs and writes its CSV, plots and Markdown.
add_test(NAME Bench.SmallestSuiteWritesItsTablesAndPlots
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_smallest.sh $<TARGET_FILE:fibresph-bench>)
set_tests_properties(Bench.SmallestSuiteWritesItsTablesAndPlots PROPERTIES LABELS unit ENVIRONMENT "OMP_NUM_THREADS=1")
# The casting's reference read from a run folder, from a saved file and from a run still running
# (--wait-for-reference), and the peers' dam break's saved one (six castings at r0 = 10 mm cut off at
# 0.3 s, about 80 s).
add_test(NAME Bench.ReferenceFromARunFolderOrASavedFile
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_reference_run.sh $<TARGET_FILE:fibresph> $<TARGET_FILE:fibresph-bench>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Bench.ReferenceFromARunFolderOrASavedFile PROPERTIES LABELS validation TIMEOUT 900
                     ENVIRONMENT "OMP_NUM_THREADS=1")

# ParaView (pvbatch with its Python modules; ../shared/TOOLCHAIN.md) opens a run with
# postproc/paraview/open_run.py. Registered only where both are installed: Debian's paraview
# (+700 MB) is not part of scripts/setup.sh, so CI does not run it.
find_program(PVBATCH_EXECUTABLE pvbatch)
find_path(PARAVIEW_PYTHON_DIR paraview/simple.py PATHS /usr/lib/python3/dist-packages ENV FIBRESPH_PARAVIEW_PYTHONPATH)
if(PVBATCH_EXECUTABLE AND PARAVIEW_PYTHON_DIR)
  add_test(NAME ParaView.OpenRunScriptSavesAScreenshot
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/postproc/paraview_open_run.sh $<TARGET_FILE:fibresph> ${PROJECT_SOURCE_DIR}
                   ${PVBATCH_EXECUTABLE} ${PARAVIEW_PYTHON_DIR})
  set_tests_properties(ParaView.OpenRunScriptSavesAScreenshot PROPERTIES LABELS unit ENVIRONMENT "OMP_NUM_THREADS=1")
  message(STATUS "ParaView script test: pvbatch ${PVBATCH_EXECUTABLE}, modules in ${PARAVIEW_PYTHON_DIR}")
else()
  message(STATUS "ParaView script test not registered: needs pvbatch and ParaView's Python modules (see README)")
endif()
