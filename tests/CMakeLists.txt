# Every tests/**/*_test.cc goes into one GoogleTest binary; every tests/**/*_test.sh is a
# ctest case run with the swarmsense binary and the source folder as arguments.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE SWARMSENSE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
# the command-line parser is the binary's own; its unit test (tests/cli/cli_args_test.cc) links it
add_executable(swarmsense_tests ${SWARMSENSE_TEST_SOURCES} ${CMAKE_SOURCE_DIR}/src/cli/cli_args.cc)
target_link_libraries(swarmsense_tests PRIVATE swarmsense_scenarios swarmsense_record GTest::gtest_main GTest::gmock)
# with MPI, the golden hashes also run through MPI under mpirun (tests/mpi/mpi_golden_hash_test.sh)
if(TARGET swarmsense_mpi)
  target_link_libraries(swarmsense_tests PRIVATE swarmsense_mpi)
endif()
target_compile_definitions(swarmsense_tests PRIVATE
  SWARMSENSE_BINARY="$<TARGET_FILE:swarmsense>")
add_dependencies(swarmsense_tests swarmsense)
gtest_discover_tests(swarmsense_tests DISCOVERY_TIMEOUT 120
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

file(GLOB_RECURSE SWARMSENSE_TEST_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.sh)
foreach(script ${SWARMSENSE_TEST_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME script.${name}
           COMMAND bash ${script} $<TARGET_FILE:swarmsense> ${CMAKE_SOURCE_DIR}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # MPI tests exit 77 (skipped) when swarmsense was built without MPI, SLURM tests when the
  # single-node cluster cannot start (tests/slurm/slurm_cluster.sh), the Python test when the
  # module was not built (SWARMSENSE_PYTHON)
  if(name MATCHES "^(mpi|slurm|python)_")
    set_tests_properties(script.${name} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endforeach()
