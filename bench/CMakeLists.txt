# Benchmarks print tables; they are not tests (speed is never asserted).
add_executable(fibresph-bench bench_poiseuille.cpp)
target_link_libraries(fibresph-bench PRIVATE fibresph_io fibresph_postproc)
target_include_directories(fibresph-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(fibresph-bench PRIVATE FIBRESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(fibresph-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
