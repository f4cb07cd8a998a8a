# The Python module: `import demdfn` (docs/python.md). The native part (_demdfn, the pybind11
# bindings in src/) and the pure-Python package (demdfn/: exceptions, figures) are assembled
# in <build>/python/demdfn, where the tests import it, and installed into the dist-packages
# folder of Debian's /usr/bin/python3.
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

set(DEMDFN_PY_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/demdfn)
file(GLOB DEMDFN_PY_BINDINGS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation (the module's few files need none, and it would add to
# the build time); symbols hidden as in any extension module.
pybind11_add_module(_demdfn NO_EXTRAS ${DEMDFN_PY_BINDINGS})
target_link_libraries(_demdfn PRIVATE demdfn::lib demdfn_warnings)
set_target_properties(_demdfn PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DEMDFN_PY_PACKAGE}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# The pure-Python files beside the native module.
file(GLOB DEMDFN_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/demdfn/*.py)
set(DEMDFN_PY_COPIES "")
foreach(file ${DEMDFN_PY_FILES})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${DEMDFN_PY_PACKAGE}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${DEMDFN_PY_PACKAGE}/${name}
    DEPENDS ${file})
  list(APPEND DEMDFN_PY_COPIES ${DEMDFN_PY_PACKAGE}/${name})
endforeach()
add_custom_target(demdfn_python ALL DEPENDS ${DEMDFN_PY_COPIES} _demdfn)

set(DEMDFN_PYTHON_INSTALL_DIR
  lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages/demdfn
  CACHE STRING "Where the package is installed, relative to the install prefix")
install(TARGETS _demdfn LIBRARY DESTINATION ${DEMDFN_PYTHON_INSTALL_DIR})
install(FILES ${DEMDFN_PY_FILES} DESTINATION ${DEMDFN_PYTHON_INSTALL_DIR})

if(DEMDFN_BUILD_TESTS)
  # The pytest suite (python/tests), release builds only (scripts/test.sh): under the
  # sanitizers the module would need the ASan runtime preloaded into Python.
  add_test(NAME PythonApi COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
    ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(PythonApi PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};DEMDFN_BINARY=$<TARGET_FILE:demdfn>;DEMDFN_SOURCE_DIR=${PROJECT_SOURCE_DIR};DEMDFN_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output/python;MPLBACKEND=Agg")
endif()
