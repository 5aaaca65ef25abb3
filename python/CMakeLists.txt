# The `dt3` Python module (pybind11), shaped like scipy.spatial.Delaunay, and its pytest suite.
# Skipped, with a message, when pybind11 or NumPy is missing (scripts/setup.sh installs them).

if(DT3_SANITIZE)
  # A sanitized extension only loads into an interpreter started with the sanitizer runtime
  # preloaded; the sanitizer builds test the library, not the binding.
  message(STATUS "dt3: Python module skipped: DT3_SANITIZE is set")
  return()
endif()

# Debian's python3-numpy, python3-scipy and python3-pytest install into /usr/bin/python3; an
# interpreter that comes first on PATH (pyenv, a venv) usually lacks them. Override with
# -DPython3_EXECUTABLE=... for another interpreter.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the dt3 module")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND)
  message(STATUS "dt3: Python module skipped: Python 3 with NumPy and its headers not found")
  return()
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "dt3: Python module skipped: pybind11 not found (Debian: pybind11-dev)")
  return()
endif()

# NO_EXTRAS: no LTO, so the FP-strict flags below stay per translation unit.
pybind11_add_module(dt3_python MODULE NO_EXTRAS
  src/module.cpp src/delaunay.cpp src/mesh_attributes.cpp src/locate.cpp)
set_target_properties(dt3_python PROPERTIES OUTPUT_NAME dt3
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(dt3_python PRIVATE dt3::dt3 dt3_warnings)
# The exact walk uses dt3's predicates (src/predicates, not public API).
target_include_directories(dt3_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(dt3_python PRIVATE DT3_VERSION="${PROJECT_VERSION}")
# The inline orient3d filter's error bound assumes every operation is rounded on its own.
set_source_files_properties(src/locate.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-frounding-math")

if(NOT DT3_BUILD_TESTS)
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, scipy.spatial"
  RESULT_VARIABLE _dt3_py_test_deps OUTPUT_QUIET ERROR_QUIET)
if(NOT _dt3_py_test_deps EQUAL 0)
  message(STATUS "dt3: Python tests skipped: ${Python3_EXECUTABLE} lacks pytest or scipy")
  return()
endif()
file(GLOB _dt3_py_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
foreach(file ${_dt3_py_tests})
  get_filename_component(name ${file} NAME_WE)
  # -p no:cacheprovider: never write .pytest_cache into the source tree.
  add_test(NAME python.${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:dt3_python>;PYTHONDONTWRITEBYTECODE=1")
endforeach()
