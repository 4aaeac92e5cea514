cmake_minimum_required(VERSION 3.22)
project(swarmsense VERSION 0.1.0 LANGUAGES CXX)

# Options carry the project prefix.
option(SWARMSENSE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SWARMSENSE_WERROR "Treat warnings as errors (on in the release preset, which CI builds)" OFF)
# The Python module (python/): needs pybind11 (pybind11-dev, python3-dev).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, whatever else is on the PATH
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
option(SWARMSENSE_PYTHON "Build the Python module swarmsense (needs pybind11)" ${pybind11_FOUND})
set(SWARMSENSE_MPI AUTO CACHE STRING
    "MPI evaluation (evolve --mpi): AUTO = on when Open MPI is found, ON = required, OFF")
set_property(CACHE SWARMSENSE_MPI PROPERTY STRINGS AUTO ON OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Determinism: no fused multiply-add contraction, never -ffast-math.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(SWARMSENSE_WERROR)
  add_compile_options(-Werror)
  # GCC 12 (Debian 12's) raises false alarms inside libstdc++'s inlined std::string and
  # std::vector code at -O2 (GCC bugs 105329 and 107852: "may overlap up to 9223372036854775813
  # bytes", "writing 1 or more bytes into a region of size 0"); they say nothing about our code
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-restrict -Wno-stringop-overflow)
  endif()
endif()

# Dependencies, all from Debian's packages (see scripts/setup.sh).
find_package(mujoco 2.2 CONFIG REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)  # replay --record (libhdf5-dev)
find_package(ZLIB REQUIRED)                           # view: the page's data, deflated (zlib1g-dev)

# Core: world, sensors, controller, evolution, evaluator (no GL, no FFmpeg).
add_library(swarmsense_core STATIC
  src/core/rng.cc
  src/core/files.cc
  src/core/interrupt.cc
  src/core/did_you_mean.cc
  src/config/config_node.cc
  src/config/frame_size.cc
  src/control/ctrnn.cc
  src/evolution/genome.cc
  src/evolution/ga.cc
  src/evolution/checkpoint.cc
  src/evolution/state_text.cc
  src/evolution/optimizer.cc
  src/evolution/cmaes.cc
  src/evolution/openai_es.cc
  src/evolution/map_elites.cc
  src/evolution/novelty_search.cc
  src/physics/mujoco_runtime.cc
  src/physics/mjcf_composer.cc
  src/physics/water.cc
  src/physics/hull_hydrostatics.cc
  src/physics/diff_drive.cc
  src/physics/kinematic_speed_limit.cc
  src/physics/kinematic_walls.cc
  src/physics/scene_xml.cc
  src/physics/predefined_pairs.cc
  src/physics/buffer_sizes.cc
  src/sensors/cone_sensor.cc
  src/sensors/wall_sensor.cc
  src/sensors/sensor_mount.cc
  src/sensors/triangulation.cc
  src/sensors/bearing_tracker.cc
  src/sensors/ray_scanner.cc
  src/comm/neighbor_grid.cc
  src/faults/fault_config.cc
  src/faults/trial_faults.cc
  src/physics/pseudo_reality.cc
  src/memory/observation_memory.cc
  src/stats/mann_whitney.cc
  src/eval/thread_pool.cc
  src/eval/trial.cc
  src/eval/external_trial.cc
  src/eval/evaluator.cc
  src/eval/reality_pool.cc
  src/mpi/trial_chunks.cc
  src/mpi/result_codec.cc
  src/mpi/generation_codec.cc
  src/run/experiment_config.cc
  src/run/run_dir.cc
  src/run/run_lock.cc
  src/run/interruptible_runner.cc
  src/run/run_progress.cc
  src/run/evolution_run.cc
  src/run/post_evaluation.cc
  src/run/transfer.cc
  src/run/transfer_card.cc
  src/run/robustness.cc
  src/run/faults_file.cc
  src/run/slurm_options.cc
  src/run/campaign_config.cc
  src/run/campaign.cc
  src/run/slurm_jobs.cc
)
target_include_directories(swarmsense_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarmsense_core PUBLIC mujoco::mujoco Eigen3::Eigen yaml-cpp tinyxml2::tinyxml2
                                             Threads::Threads)
target_compile_definitions(swarmsense_core PUBLIC
  SWARMSENSE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# Scenarios: one folder per task, built on the core.
add_library(swarmsense_scenarios STATIC
  scenarios/registry.cc
  scenarios/common/scenario_config.cc
  scenarios/common/common_config.cc
  scenarios/common/robot_sites.cc
  scenarios/common/swarm_scene.cc
  scenarios/common/thrust_view.cc
  scenarios/common/start_layout.cc
  scenarios/common/fault_inputs.cc
  scenarios/common/sensor_profiles.cc
  scenarios/foraging/foraging_config.cc
  scenarios/foraging/foraging_world.cc
  scenarios/foraging/foraging_scenario.cc
  scenarios/predator_prey/predator_prey_config.cc
  scenarios/predator_prey/predator_prey_world.cc
  scenarios/predator_prey/predator_prey_scenario.cc
  scenarios/nest_foraging/nest_foraging_config.cc
  scenarios/nest_foraging/nest_foraging_world.cc
  scenarios/nest_foraging/nest_foraging_scenario.cc
  scenarios/intruder/intruder_config.cc
  scenarios/intruder/intruder_world.cc
  scenarios/intruder/intruder_scenario.cc
)
target_link_libraries(swarmsense_scenarios PUBLIC swarmsense_core)

# Full-state recordings of a trial (replay --record as HDF5, view as one HTML page).
add_library(swarmsense_record STATIC
  src/record/trial_recording.cc
  src/record/hdf5_record.cc
  src/record/viewer_page.cc
)
target_link_libraries(swarmsense_record PUBLIC swarmsense_core PRIVATE PkgConfig::HDF5 ZLIB::ZLIB)

# The command-line tool wires core and scenarios together. Its version text names the git
# revision, regenerated at every build (cmake/git_revision.cmake).
set(SWARMSENSE_REVISION_CC ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.cc)
set(SWARMSENSE_REVISION_ARGS -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${SWARMSENSE_REVISION_CC}
    -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_revision.cmake)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/generated)
execute_process(COMMAND ${CMAKE_COMMAND} ${SWARMSENSE_REVISION_ARGS})
add_custom_target(swarmsense_git_revision
  COMMAND ${CMAKE_COMMAND} ${SWARMSENSE_REVISION_ARGS}
  BYPRODUCTS ${SWARMSENSE_REVISION_CC}
  COMMENT "git revision for --version")
add_executable(swarmsense
  src/cli/main.cc
  src/cli/verbs.cc
  ${SWARMSENSE_REVISION_CC}
  src/cli/cli_args.cc
  src/cli/commands.cc
  src/cli/evolve_target.cc
  src/cli/evolve_mpi_command.cc
  src/cli/mpi_job.cc
  src/cli/run_selection.cc
  src/cli/bench_command.cc
  src/cli/bench_measure.cc
  src/cli/render_commands.cc
  src/cli/campaign_commands.cc
  src/cli/slurm_submit.cc
  src/cli/robustness_command.cc
  src/cli/transfer_card_command.cc
  src/cli/figure_script.cc
  src/cli/view_command.cc
  src/cli/scenarios_command.cc
)
target_link_libraries(swarmsense PRIVATE swarmsense_scenarios swarmsense_renderers swarmsense_record)
add_dependencies(swarmsense swarmsense_git_revision)

# MPI evaluation (src/mpi): rank 0 evolves, ranks >= 1 run its trials. Its wire format and work
# queue (in swarmsense_core) are plain C++; what calls MPI is built only when MPI is found.
if(NOT SWARMSENSE_MPI STREQUAL "OFF")
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, not the deprecated C++ bindings
  if(SWARMSENSE_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS CXX)
  else()
    find_package(MPI COMPONENTS CXX)
  endif()
endif()
if(MPI_CXX_FOUND)
  add_library(swarmsense_mpi STATIC
    src/mpi/mpi_session.cc
    src/mpi/mpi_calls.cc
    src/mpi/mpi_trial_runner.cc
    src/mpi/mpi_trial_worker.cc
  )
  target_link_libraries(swarmsense_mpi PUBLIC swarmsense_core MPI::MPI_CXX)
  target_compile_definitions(swarmsense_mpi PUBLIC SWARMSENSE_HAVE_MPI)
  target_link_libraries(swarmsense PRIVATE swarmsense_mpi)
  message(STATUS "swarmsense: MPI evaluation on (MPI ${MPI_CXX_VERSION})")
else()
  message(STATUS "swarmsense: MPI evaluation off (evolve --mpi reports it)")
endif()

if(SWARMSENSE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Renderers (OSMesa, FFmpeg), after the tests so that they can link the test binary.
add_subdirectory(renderers)

# The Python module (a shared object) links core, scenarios and renderers: position-independent
# code, which leaves every trial's numbers as they were (tests/run/golden_hash_test.cc).
if(SWARMSENSE_PYTHON)
  set_target_properties(swarmsense_core swarmsense_scenarios swarmsense_renderers
                        PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_subdirectory(python)
endif()
