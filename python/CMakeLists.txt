# The Python module `swarmsense` (docs/python.md), built into build/<preset>/python/ for the
# Python 3 that CMake found (Debian's /usr/bin/python3).
pybind11_add_module(swarmsense_python MODULE swarmsense_module.cc)
set_target_properties(swarmsense_python PROPERTIES
  OUTPUT_NAME swarmsense
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(swarmsense_python PRIVATE swarmsense_scenarios)
