# Every dependency is a Debian 12 package (scripts/setup.sh installs them).

# Eigen before VTK: VTK ships its own FindEigen3 (see TOOLCHAIN.md).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# SuiteSparse 5.12 on Debian has neither a CMake config nor a .pc file.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
set(_suitesparse_libs)
foreach(_lib cholmod umfpack amd colamd camd ccolamd suitesparseconfig)
  find_library(SUITESPARSE_${_lib}_LIBRARY NAMES ${_lib} REQUIRED)
  list(APPEND _suitesparse_libs ${SUITESPARSE_${_lib}_LIBRARY})
endforeach()
add_library(SuiteSparse::SuiteSparse INTERFACE IMPORTED)
set_target_properties(SuiteSparse::SuiteSparse PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${SUITESPARSE_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${_suitesparse_libs}")

# hypre's algebraic multigrid for the PPE where it must scale (sim/linear_solver_hypre.cpp); Debian's
# libhypre-dev has no CMake config. It is built on MPI (found below, with VTK's need for it).
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY NAMES HYPRE REQUIRED)

find_package(OpenMP REQUIRED COMPONENTS CXX)
# CRC-32 of checkpoints (io/checkpoint).
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
# CGAL builds the moulds and hoppers (geometry/); found here so a missing package fails at configure.
find_package(CGAL REQUIRED)

# VTK's ChartsCore links VTK::mpi, whose interface names MPI::MPI_C (Debian's libvtk9-dev pulls in
# libopenmpi-dev): find it first, with C enabled, or generation fails.
find_package(MPI REQUIRED COMPONENTS C)
add_library(Hypre::Hypre INTERFACE IMPORTED)
set_target_properties(Hypre::Hypre PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${HYPRE_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${HYPRE_LIBRARY};MPI::MPI_C"
  INTERFACE_COMPILE_DEFINITIONS "OMPI_SKIP_MPICXX")
# Rendering (postproc/render, plots): vtk_module_autoinit on the rendering target is mandatory,
# without it rendering segfaults (../shared/TOOLCHAIN.md).
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor IOCore IOXML IOXMLParser IOImage
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle
  ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2)

# The renderer holds one connection to the X server for as long as it renders (postproc/private_x_server).
find_package(X11 REQUIRED)

find_package(GTest REQUIRED)
