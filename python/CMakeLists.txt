# The Python module `jamscope`: pybind11 bindings of the engine, storage (jam_io) and the
# renderer (jam_viz), for Debian's /usr/bin/python3 with numpy. The package is assembled in
# build/python/jamscope (the compiled _core and __init__.py), so
#   PYTHONPATH=build/python /usr/bin/python3 -c "import jamscope"
# works without installing anything.
set(JAM_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "the Python interpreter the module is built for (Debian's, which has python3-numpy)")

set(jam_python_missing "")
if(NOT TARGET jam_io OR NOT TARGET jam_sweep OR NOT TARGET jam_viz)
  string(APPEND jam_python_missing " the storage and viz libraries (JAM_BUILD_IO, JAM_BUILD_VIZ);")
endif()
if(JAM_SANITIZE)
  # An ASan-instrumented module cannot be loaded into an uninstrumented interpreter.
  string(APPEND jam_python_missing " a build without JAM_SANITIZE;")
endif()
if(NOT EXISTS ${JAM_PYTHON_EXECUTABLE})
  string(APPEND jam_python_missing " ${JAM_PYTHON_EXECUTABLE};")
else()
  execute_process(COMMAND ${JAM_PYTHON_EXECUTABLE} -c "import numpy"
                  RESULT_VARIABLE jam_numpy_rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT jam_numpy_rc EQUAL 0)
    string(APPEND jam_python_missing " numpy for ${JAM_PYTHON_EXECUTABLE} (python3-numpy);")
  endif()
  set(Python3_EXECUTABLE ${JAM_PYTHON_EXECUTABLE})
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(NOT Python3_FOUND)
    string(APPEND jam_python_missing " the Python 3 headers (python3-dev);")
  endif()
endif()
if(jam_python_missing STREQUAL "")
  find_package(pybind11 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    string(APPEND jam_python_missing " pybind11 (pybind11-dev);")
  endif()
endif()
if(NOT jam_python_missing STREQUAL "")
  message(STATUS "jamscope: the Python module is skipped; missing:${jam_python_missing} "
                 "tools/install-deps installs the Debian packages")
  return()
endif()

# The module is a shared object: the static libraries it takes in are compiled as PIC.
set_target_properties(jam_engine jam_io jam_sweep jam_viz PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(jam_python_package ${PROJECT_BINARY_DIR}/python/jamscope)
# NO_EXTRAS: no LTO, so the engine code the module runs is compiled as the console's is.
pybind11_add_module(jam_python NO_EXTRAS module.cpp configuration_py.cpp protocols_py.cpp
                    files_py.cpp render_py.cpp analysis_py.cpp run_file_py.cpp keys.cpp
                    sweep_py.cpp)
set_target_properties(jam_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${jam_python_package})
target_link_libraries(jam_python PRIVATE jam_engine jam_io jam_sweep jam_viz jam_warnings)
foreach(part __init__ _results)
  configure_file(jamscope/${part}.py ${jam_python_package}/${part}.py COPYONLY)
endforeach()

if(JAM_BUILD_TESTS)
  # pytest, from the source tree's tests, against the module in the build tree. The console
  # comparison runs build/tui/jamscope.
  set(jam_pytest_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "PYTHONDONTWRITEBYTECODE=1")
  if(TARGET jamscope)
    list(APPEND jam_pytest_env "JAMSCOPE_EXE=$<TARGET_FILE:jamscope>")
  else()
    list(APPEND jam_pytest_env "JAMSCOPE_EXE=")  # the console tests are skipped
  endif()
  foreach(suite configuration protocols training sweep files render console docs defaults analysis
                tutorial)
    add_test(NAME python.${suite}
             COMMAND ${JAM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${suite}.py)
    set_tests_properties(python.${suite} PROPERTIES LABELS python TIMEOUT 300
                         ENVIRONMENT "${jam_pytest_env}")
  endforeach()
endif()
