cmake_minimum_required(VERSION 3.18)
project(sphwave C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_C_FLAGS_RELEASE "-O3 -march=native -DNDEBUG")
add_compile_options(-Wall -Wextra)
# M_PI and friends under -std=c11
add_compile_definitions(_DEFAULT_SOURCE _POSIX_C_SOURCE=200809L)

find_package(MPI REQUIRED COMPONENTS C)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc>=3.18)
pkg_check_modules(HDF5P REQUIRED IMPORTED_TARGET hdf5-openmpi) # PETSc.pc exports neither MPI nor HDF5 flags
pkg_check_modules(CHECK REQUIRED IMPORTED_TARGET check)

# One folder per concern: particles, physics, parallel, scenes, io, driver. A new scene file is picked up here
# (re-run cmake) and listed in the table of src/scenes/scene.c.
file(GLOB SPH_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/scenes/*.c)
add_library(sphcore STATIC
  src/particles/particles.c
  src/physics/params.c
  src/physics/rates.c
  src/physics/series.c
  src/parallel/decomp.c
  src/parallel/migrate.c
  src/parallel/halo.c
  src/parallel/celllist.c
  ${SPH_SCENES}
  src/io/probes.c
  src/io/snapshot.c
  src/io/output.c
  src/driver/setup.c
  src/driver/sim.c
  src/driver/run.c)
target_include_directories(sphcore PUBLIC include)
target_link_libraries(sphcore PUBLIC PkgConfig::PETSC PkgConfig::HDF5P MPI::MPI_C m)

add_executable(sphwave src/main.c)
target_link_libraries(sphwave PRIVATE sphcore)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
