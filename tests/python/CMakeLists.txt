# pytest tests of the Python module and scripts/dask-eval (docs/python.md), run by CTest with
# the built module on PYTHONPATH; one pytest run, so both files share the simulated fixture.
# Only where the module is built (MONOSCAN_WITH_PYTHON).
if(NOT MONOSCAN_PYTHON_BUILT)
  return()
endif()
add_test(NAME python_module
         COMMAND ${MONOSCAN_PYTHON3} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES
  ENVIRONMENT "PYTHONPATH=${MONOSCAN_PYTHON_DIR};MONOSCAN_BIN=$<TARGET_FILE:monoscan>;MONOSCAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  TIMEOUT 300)
