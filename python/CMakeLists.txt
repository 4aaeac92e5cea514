# The Python package `swarmsense` (docs/python.md), built into build/<preset>/python/swarmsense/
# for the Python 3 that CMake found (Debian's /usr/bin/python3): the compiled part `_core` and
# the package's Python files (swarmsense/), copied again whenever one changes.
set(SWARMSENSE_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/swarmsense)
pybind11_add_module(swarmsense_python MODULE swarmsense_module.cc py_trial.cc)
set_target_properties(swarmsense_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${SWARMSENSE_PACKAGE_DIR})
target_link_libraries(swarmsense_python PRIVATE swarmsense_scenarios swarmsense_renderers)
file(GLOB SWARMSENSE_PACKAGE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/swarmsense/*.py)
foreach(file ${SWARMSENSE_PACKAGE_FILES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${SWARMSENSE_PACKAGE_DIR}/${name} COPYONLY)
endforeach()
