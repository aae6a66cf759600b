cmake_minimum_required(VERSION 3.20)
project(fibresph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Before the dependencies: CGAL's config declares BUILD_TESTING OFF when it is not yet set.
include(CTest)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)

add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(sim)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(postproc)
add_subdirectory(app)
add_subdirectory(bench)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
