find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(swarmsense_tests
  dummy_test.cc
)
target_link_libraries(swarmsense_tests PRIVATE swarmsense_scenarios GTest::gtest_main)
gtest_discover_tests(swarmsense_tests DISCOVERY_TIMEOUT 60)
