cmake_minimum_required(VERSION 3.22)
project(skillbridge VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# why: no -ffast-math; bit-reproducibility needs IEEE semantics (docs/physics.md).
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# why: GCC contracts a * b + c into an FMA where the target has one (C++ defaults to
# -ffp-contract=fast); off, an expression rounds the same in every build flavour
add_compile_options(-ffp-contract=off)
# why OFF: the x86-64 baseline build gives the same bits on every x86-64 machine, and the
# networks' kernels pick the CPU's vector width at run time anyway (rl/simd_level.h). ON
# compiles everything for this CPU (-march=native), with numbers reproducible only between
# builds for the same CPU and no measurable gain since those kernels (docs/benchmarks.md).
option(SKILLBRIDGE_NATIVE "compile for this machine's CPU (-march=native); not bit-portable" OFF)
if(SKILLBRIDGE_NATIVE)
  # GCC 12 warns falsely inside its own AVX-512 intrinsics under Eigen
  add_compile_options(-march=native -Wno-maybe-uninitialized)
  set(SB_BUILD_FLAVOR native)
else()
  set(SB_BUILD_FLAVOR portable)
endif()

find_package(PkgConfig REQUIRED)
# Bullet's double-precision build, as PyBullet uses; the pc file adds -DBT_USE_DOUBLE_PRECISION.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(doctest REQUIRED)
find_package(nlohmann_json REQUIRED)
# why: Debian's mujoco CMake package points at libqhull headers it does not depend on, so the
# library is found directly. MuJoCo serves the side-by-side benchmarks and the fidelity tests
# against the reference scenes (src/fidelity); scripts/setup.sh installs it.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(NOT MUJOCO_INCLUDE_DIR OR NOT MUJOCO_LIBRARY)
  message(FATAL_ERROR "MuJoCo (Debian libmujoco-dev) not found: run scripts/setup.sh")
endif()
find_package(Threads REQUIRED)
# Training over MPI ranks (docs/distributed.md): Debian's Open MPI (libopenmpi-dev), on when found.
# A plain run of an MPI build makes no MPI call (src/dist/mpi_session.h).
find_package(MPI COMPONENTS C QUIET)
option(SKILLBRIDGE_MPI "train over MPI ranks under mpirun (Open MPI)" ${MPI_C_FOUND})
if(SKILLBRIDGE_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "SKILLBRIDGE_MPI=ON but MPI was not found: run scripts/setup.sh")
endif()

set(SB_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
configure_file(src/common/build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.h @ONLY)

# Each library globs its own folder, so adding a file needs no edit here.
function(sb_library name dir)
  file(GLOB _srcs CONFIGURE_DEPENDS ${dir}/*.cc)
  if(_srcs)
    add_library(${name} STATIC ${_srcs})
    target_include_directories(${name} PUBLIC ${SB_SOURCE_ROOT} ${SB_SOURCE_ROOT}/src
                               ${CMAKE_BINARY_DIR}/generated)
    target_link_libraries(${name} PUBLIC ${ARGN})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${SB_SOURCE_ROOT} ${SB_SOURCE_ROOT}/src
                               ${CMAKE_BINARY_DIR}/generated)
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

sb_library(sb_common src/common Eigen3::Eigen)
sb_library(sb_physics src/physics sb_common PkgConfig::BULLET PkgConfig::URDFDOM PkgConfig::TINYXML
           assimp::assimp)
sb_library(sb_env src/env sb_common)
sb_library(sb_tasks tasks sb_env sb_physics)
sb_library(sb_rl src/rl sb_env Threads::Threads)
# the paper's method (transition policies, proximity predictors, HrlTrainer) on the learning core
sb_library(sb_hrl src/hrl sb_rl)
# the MPI layer: an rl::Collective on Open MPI; src/rl itself never includes mpi.h
sb_library(sb_dist src/dist sb_rl)
if(SKILLBRIDGE_MPI)
  target_link_libraries(sb_dist PUBLIC MPI::MPI_C)
  # the C API only: Open MPI's mpi.h otherwise pulls in its deprecated C++ bindings
  target_compile_definitions(sb_dist PRIVATE SB_HAVE_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
sb_library(sb_render render sb_common PkgConfig::OSMESA assimp::assimp Threads::Threads)
sb_library(sb_app src/app sb_tasks sb_hrl sb_render)
sb_library(sb_fidelity src/fidelity sb_tasks ${MUJOCO_LIBRARY})
target_include_directories(sb_fidelity PUBLIC ${MUJOCO_INCLUDE_DIR})

file(GLOB _cli_srcs CONFIGURE_DEPENDS src/cli/*.cc)
add_executable(skillbridge ${_cli_srcs})
target_link_libraries(skillbridge PRIVATE sb_app sb_tasks sb_hrl sb_dist sb_rl sb_render sb_fidelity CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_compile_definitions(skillbridge PRIVATE SB_HAVE_MUJOCO=1)

enable_testing()
add_subdirectory(tests)
# The Python module (docs/python.md); skipped with a message when pybind11-dev is missing.
add_subdirectory(python)
