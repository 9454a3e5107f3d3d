find_package(Catch2 2 QUIET)
if(NOT Catch2_FOUND)
  message(FATAL_ERROR "the tests need Catch2: install the Debian package 'catch2' (or run scripts/setup.sh)")
endif()
include(Catch)
add_executable(ocp_group_tests
  test_main.cpp
  test_models.cpp
  test_hamiltonian.cpp
  test_problem_loader.cpp
  test_indirect.cpp
  test_indirect_shooting.cpp
  test_extremal_continuation.cpp
  test_direct.cpp
  test_soma.cpp
  test_islands.cpp
  test_batch_kernel.cpp
  test_cli.cpp
  test_refinement.cpp
  test_hard_refinement.cpp
  test_weighted_fallback.cpp
  test_dual_start.cpp
  test_extremal_stage.cpp
  test_validation.cpp
  test_hostile_input.cpp
  test_faults.cpp
  test_process_pool.cpp
  test_stage_truth.cpp
  test_route_rollout.cpp
)
target_compile_options(ocp_group_tests PRIVATE ${OCP_WARNINGS})
target_compile_definitions(ocp_group_tests PRIVATE
  OCP_GROUP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OCP_GROUP_EXE="$<TARGET_FILE:ocp_group>")
target_link_libraries(ocp_group_tests PRIVATE ocp_group_lib Catch2::Catch2 yaml-cpp)
add_dependencies(ocp_group_tests ocp_group)
catch_discover_tests(ocp_group_tests)

# No file of the library includes a header of a later stage (docs/architecture.md).
add_test(NAME include_layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR})

# An outside project builds against the installed package (not under the sanitizers: the consumer
# would need their runtime too).
if(NOT OCP_GROUP_SANITIZE)
add_test(NAME installed_package_consumer
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-check -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check.cmake)
endif()

# The figure command turns a run directory into PNG files.
find_program(OCP_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME figures_from_run
  COMMAND ${CMAKE_COMMAND} -E env OCP_GROUP_EXE=$<TARGET_FILE:ocp_group> OCP_PYTHON=${OCP_DEBIAN_PYTHON}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/figures-check)

# The MPI island model through the command: 2 ranks, oversubscribed (the machine may have fewer
# cores), as root with --allow-run-as-root (check_mpi.sh decides). OpenMPI's own allocations are
# never freed before exit, so LeakSanitizer is off for these (the rest of ASan and UBSan stay on).
if(OCP_GROUP_MPI)
  find_program(OCP_MPIRUN NAMES mpirun)
  if(NOT OCP_MPIRUN)
    message(FATAL_ERROR "the MPI tests need mpirun: install the Debian package 'openmpi-bin' (or run scripts/setup.sh)")
  endif()
  # check_mpi.sh sigterm gives the slower sanitized ranks longer before mpirun's SIGKILL.
  set(OCP_MPI_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  if(OCP_GROUP_SANITIZE)
    list(APPEND OCP_MPI_TEST_ENV "OCP_GROUP_SANITIZED=1")
  endif()
  # The fault scenarios run the command through a test-only driver that injects the fault through
  # the library's hooks (mpi_faults_main.cpp); the command itself has none.
  add_executable(ocp_group_mpi_faults mpi_faults_main.cpp)
  target_compile_options(ocp_group_mpi_faults PRIVATE ${OCP_WARNINGS})
  target_include_directories(ocp_group_mpi_faults PRIVATE ${PROJECT_SOURCE_DIR}/apps)
  target_link_libraries(ocp_group_mpi_faults PRIVATE ocp_group_app)
  add_dependencies(ocp_group_tests ocp_group_mpi_faults)
  foreach(scenario reproducible one_rank rank_exits runs_spread sigterm refine_spread refine_sigterm refine_task_throws)
    add_test(NAME mpi_island_${scenario}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi.sh $<TARGET_FILE:ocp_group> ${scenario}
              ${CMAKE_CURRENT_BINARY_DIR}/mpi-check-${scenario} $<TARGET_FILE:ocp_group_mpi_faults>)
    set_tests_properties(mpi_island_${scenario} PROPERTIES TIMEOUT 180 ENVIRONMENT "${OCP_MPI_TEST_ENV}")
  endforeach()
else()
  # Built without MPI: the command refuses to run as P > 1 copies under mpirun (where there is one).
  find_program(OCP_MPIRUN NAMES mpirun)
  if(OCP_MPIRUN)
    add_test(NAME mpirun_refused_without_mpi
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi.sh $<TARGET_FILE:ocp_group> refused_without_mpi
              ${CMAKE_CURRENT_BINARY_DIR}/mpi-check-refused_without_mpi)
    set_tests_properties(mpirun_refused_without_mpi PROPERTIES TIMEOUT 120
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
endif()

# The Python module (python/): its pytest suite against the built package, with the system's python3.
if(OCP_GROUP_PYTHON)
  add_test(NAME python_module
    COMMAND ${CMAKE_COMMAND} -E env OCP_GROUP_PYTHON_DIR=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
            OCP_GROUP_SOURCE_DIR=${PROJECT_SOURCE_DIR}
            ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python_module PROPERTIES TIMEOUT 300)
endif()

# The animation of a run: ocp_group_plot.py --animate writes motion.gif (checked: frames, decodes, size).
add_test(NAME animation_from_run
  COMMAND ${CMAKE_COMMAND} -E env OCP_GROUP_EXE=$<TARGET_FILE:ocp_group> OCP_PYTHON=${OCP_DEBIAN_PYTHON}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/check_animation.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/animation-check)
set_tests_properties(animation_from_run PROPERTIES TIMEOUT 300)
