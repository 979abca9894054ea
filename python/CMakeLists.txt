# The `monoscan` Python module (docs/python.md): pybind11 + numpy (Debian pybind11-dev,
# python3-pybind11, python3-numpy). It sits beside apps/ rather than in src/: it is an adapter
# over the library and the CLI's job functions (run_scan, run_eval, make_scanner), which it
# compiles in so that its scans and metrics are the command line's, not a copy of them.
# Debian's interpreter, which has numpy and pybind11, comes first; another python3 on PATH (a
# pyenv or virtualenv one) may have neither. Pass -DPython3_EXECUTABLE=... to choose.
if(NOT Python3_EXECUTABLE)
  find_program(MONOSCAN_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(MONOSCAN_DEBIAN_PYTHON3)
    set(Python3_EXECUTABLE ${MONOSCAN_DEBIAN_PYTHON3})
  endif()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy"
                  RESULT_VARIABLE MONOSCAN_NUMPY_MISSING OUTPUT_QUIET ERROR_QUIET)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR MONOSCAN_NUMPY_MISSING OR NOT pybind11_FOUND)
  message(STATUS "MONOSCAN_WITH_PYTHON: python3 with numpy and pybind11 not found "
                 "(scripts/install-deps installs them): the Python module is not built")
  set(MONOSCAN_PYTHON_BUILT OFF PARENT_SCOPE)
  return()
endif()

set(app ${PROJECT_SOURCE_DIR}/apps/monoscan)
pybind11_add_module(monoscan_python MODULE NO_EXTRAS monoscan_module.cpp
                    $<TARGET_OBJECTS:monoscan_cli_jobs> ${app}/cmd_scan.cpp)
set_target_properties(monoscan_python PROPERTIES OUTPUT_NAME monoscan
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                      UNITY_BUILD OFF)
target_include_directories(monoscan_python PRIVATE ${app})
target_link_libraries(monoscan_python PRIVATE monoscan::pipeline monoscan::io CLI11::CLI11
                      TBB::tbb)
# reporting.cpp's print_feature_study needs feature_study_jobs.cpp, and cmd_scan.cpp's other
# methods scan_dispatch.cpp, which the module does not use: unused functions (a section each,
# as in monoscan_cli_jobs) are left out at link time rather than those files pulled in.
target_compile_options(monoscan_python PRIVATE -ffunction-sections -fdata-sections)
target_link_options(monoscan_python PRIVATE -Wl,--gc-sections)
monoscan_set_warnings(monoscan_python)
set(MONOSCAN_PYTHON_BUILT ON PARENT_SCOPE)
set(MONOSCAN_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
set(MONOSCAN_PYTHON3 ${Python3_EXECUTABLE} PARENT_SCOPE)
