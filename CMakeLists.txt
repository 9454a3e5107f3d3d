cmake_minimum_required(VERSION 3.25)
project(ocp_group VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OCP_GROUP_BUILD_TESTS "Build the test suite" ON)
option(OCP_GROUP_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(OCP_GROUP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Each dependency is a Debian 12 package; name the package when it is missing.
macro(ocp_require pkg debian)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "ocp_group needs ${pkg}: install the Debian package '${debian}' "
                        "(or run scripts/setup.sh)")
  endif()
endmacro()
ocp_require(Eigen3 libeigen3-dev 3.4 NO_MODULE)
ocp_require(SUNDIALS libsundials-dev 6.4)
ocp_require(yaml-cpp libyaml-cpp-dev 0.7)
ocp_require(CLI11 libcli11-dev)
ocp_require(fmt libfmt-dev)
find_package(Threads REQUIRED)
# IPOPT (refinement NLP) has no CMake package in Debian; pkg-config finds it.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt>=3.11)
endif()
if(NOT IPOPT_FOUND)
  message(FATAL_ERROR "ocp_group needs IPOPT: install the Debian packages 'coinor-libipopt-dev' and "
                      "'pkg-config' (or run scripts/setup.sh)")
endif()

# MPI (the island model, mpi_islands.hpp) is optional: on when found, and the library and the command
# build and work without it.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, not the removed C++ bindings
find_package(MPI QUIET COMPONENTS CXX)
option(OCP_GROUP_MPI "Build the MPI island model (Debian: libopenmpi-dev, openmpi-bin)" ${MPI_CXX_FOUND})
if(OCP_GROUP_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "OCP_GROUP_MPI needs MPI: install the Debian packages 'libopenmpi-dev' and 'openmpi-bin' "
                      "(or run scripts/setup.sh), or configure with -DOCP_GROUP_MPI=OFF")
endif()
message(STATUS "ocp_group: MPI island model ${OCP_GROUP_MPI}")

set(OCP_WARNINGS -Wall -Wextra -Wpedantic)
if(OCP_GROUP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/ocp_group/version.hpp @ONLY)

add_library(ocp_group_lib STATIC
  src/models/model_registry.cpp
  src/problem/group.cpp
  src/evaluation/penalty_hamiltonian.cpp
  src/optimizer/search_space.cpp
  src/evaluation/shooting_evaluator.cpp
  src/problem/problem.cpp
  src/problem/problem_validation.cpp
  src/problem/example_problems.cpp
  src/problem/problem_loader.cpp
  src/problem/run_overrides.cpp
  src/evaluation/integrator.cpp
  src/evaluation/controlled_state_system.cpp
  src/evaluation/cvode_integrator.cpp
  src/evaluation/indirect_evaluator.cpp
  src/evaluation/direct_evaluator.cpp
  src/support/worker_pool.cpp
  src/support/process_pool.cpp
  src/support/task_runner.cpp
  src/evaluation/batch_kernel.cpp
  src/evaluation/lanes/lanes_sse2.cpp
  src/evaluation/lanes/lanes_avx2.cpp
  src/evaluation/lanes/lanes_avx512.cpp
  src/optimizer/modified_soma.cpp
  src/optimizer/migration.cpp
  src/optimizer/thread_islands.cpp
  src/evaluation/verification.cpp
  src/refinement/transcription.cpp
  src/refinement/transcription_hessian.cpp
  src/refinement/nlp_solver.cpp
  src/refinement/dual_start.cpp
  src/search/route_class.cpp
  src/problem/time_scale.cpp
  src/refinement/path_trajectory.cpp
  src/refinement/geometric_starts.cpp
  src/refinement/route_rollout.cpp
  src/refinement/rollout_starts.cpp
  src/problem/layout_shift.cpp
  src/refinement/refinement_stage.cpp
  src/refinement/hard_refinement.cpp
  src/refinement/weighted_fallback.cpp
  src/evaluation/constraint_check.cpp
  src/evaluation/replay_verdict.cpp
  src/extremal/smoothed_hamiltonian.cpp
  src/extremal/shooting_system.cpp
  src/extremal/indirect_shooting.cpp
  src/extremal/extremal_continuation.cpp
  src/extremal/extremal_stage.cpp
  src/solve.cpp
  src/output/output.cpp
  src/output/output_directory.cpp
)
add_library(ocp_group::ocp_group ALIAS ocp_group_lib)
# The lane kernels: one copy per instruction set, picked at run time (src/evaluation/batch_kernel.cpp), so the
# binary runs on any x86-64. Each uses its own namespace and no library header (lane_problem.hpp).
set(OCP_LANE_FLAGS -fno-math-errno -ffp-contract=fast --param=sra-max-scalarization-size-Ospeed=16384)
set_source_files_properties(src/evaluation/lanes/lanes_sse2.cpp PROPERTIES COMPILE_OPTIONS "${OCP_LANE_FLAGS}")
set_source_files_properties(src/evaluation/lanes/lanes_avx2.cpp PROPERTIES COMPILE_OPTIONS "${OCP_LANE_FLAGS};-mavx2;-mfma")
set_source_files_properties(src/evaluation/lanes/lanes_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "${OCP_LANE_FLAGS};-mavx512f;-mavx2;-mfma;-mprefer-vector-width=512")
# Position-independent, so the Python module (python/) can link the static library into a shared object.
set_target_properties(ocp_group_lib PROPERTIES OUTPUT_NAME ocp_group EXPORT_NAME ocp_group POSITION_INDEPENDENT_CODE ON)
target_include_directories(ocp_group_lib PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include>)
target_compile_options(ocp_group_lib PRIVATE ${OCP_WARNINGS})
# MPI comes before IPOPT on the link line: IPOPT's sequential MUMPS exports stub MPI_Init & co., and
# the first library named is the one whose symbols the program binds.
if(OCP_GROUP_MPI)
  target_sources(ocp_group_lib PRIVATE src/search/mpi_session.cpp src/search/mpi_islands.cpp src/search/mpi_tasks.cpp)
  target_link_libraries(ocp_group_lib PRIVATE MPI::MPI_CXX)
endif()
target_link_libraries(ocp_group_lib
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE SUNDIALS::cvode_static SUNDIALS::nvecserial_static yaml-cpp fmt::fmt PkgConfig::IPOPT)

# The command's parts (apps/command.hpp: run_command), shared by the command and the tests' MPI fault
# driver (tests/mpi_faults_main.cpp).
add_library(ocp_group_app STATIC apps/command.cpp apps/command_line.cpp apps/settings.cpp apps/ranks.cpp
            apps/signals.cpp apps/run.cpp apps/series.cpp apps/progress.cpp apps/check.cpp)
target_compile_options(ocp_group_app PRIVATE ${OCP_WARNINGS})
target_link_libraries(ocp_group_app PUBLIC ocp_group_lib PRIVATE CLI11::CLI11 fmt::fmt)
target_compile_definitions(ocp_group_app PRIVATE OCP_GROUP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                OCP_GROUP_WITH_MPI=$<BOOL:${OCP_GROUP_MPI}>)
add_executable(ocp_group apps/ocp_group.cpp)
target_compile_options(ocp_group PRIVATE ${OCP_WARNINGS})
target_link_libraries(ocp_group PRIVATE ocp_group_app)

if(OCP_GROUP_BUILD_BENCH)
  foreach(b bench_evaluator bench_soma bench_fma_limit bench_transcription)
    add_executable(${b} bench/${b}.cpp)
    target_compile_options(${b} PRIVATE ${OCP_WARNINGS})
    target_link_libraries(${b} PRIVATE ocp_group_lib fmt::fmt)
  endforeach()
endif()

# --- install and exported package -------------------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS ocp_group_lib EXPORT ocp_groupTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS ocp_group RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ocp_group DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/ocp_group/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ocp_group)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ocp_group)
install(EXPORT ocp_groupTargets NAMESPACE ocp_group:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ocp_group)
configure_package_config_file(cmake/ocp_groupConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ocp_groupConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ocp_group)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ocp_groupConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ocp_groupConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ocp_groupConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ocp_group)

# The Python module `ocp_group` (python/): built when pybind11 is found (Debian: pybind11-dev), never
# in the sanitized build (a normal python3 cannot load an ASan-instrumented extension).
if(NOT OCP_GROUP_SANITIZE)
  # The system's python3 (Debian's /usr/bin/python3), not one earlier on PATH, is the one the module
  # is built for and installed into.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 QUIET COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
endif()
if(pybind11_FOUND)
  set(OCP_GROUP_PYTHON ON)
  add_subdirectory(python)
else()
  set(OCP_GROUP_PYTHON OFF)
endif()
message(STATUS "ocp_group: Python module ${OCP_GROUP_PYTHON}")

if(OCP_GROUP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
