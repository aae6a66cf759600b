# Benchmarks print tables; they are not tests (speed is never asserted).
add_executable(fibresph-bench bench_poiseuille.cpp)
target_link_libraries(fibresph-bench PRIVATE fibresph_io fibresph_postproc)
target_include_directories(fibresph-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(fibresph-bench PRIVATE FIBRESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(fibresph-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(fibresph-bench-dam-break bench_dam_break.cpp)
target_link_libraries(fibresph-bench-dam-break PRIVATE fibresph_io fibresph_postproc)
target_include_directories(fibresph-bench-dam-break PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(fibresph-bench-dam-break PRIVATE FIBRESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(fibresph-bench-dam-break PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
