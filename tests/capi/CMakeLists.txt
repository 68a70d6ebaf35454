# The C interface and the Python module (lib/capi) against the command line. Needs a Python 3
# with numpy (Debian: python3-numpy); without one the test is not registered, and CMake says so.
find_package(Python3 COMPONENTS Interpreter)
set(GRANVISC_TEST_PYTHON "")
foreach(py ${Python3_EXECUTABLE} /usr/bin/python3)
  if(py AND NOT GRANVISC_TEST_PYTHON)
    execute_process(COMMAND ${py} -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(GRANVISC_TEST_PYTHON ${py})
    endif()
  endif()
endforeach()
if(GRANVISC_TEST_PYTHON)
  add_test(NAME "capi: the Python module gives element --tensor's and --batch's numbers"
           COMMAND ${GRANVISC_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_python.py $<TARGET_FILE:granvisc>)
  set_tests_properties("capi: the Python module gives element --tensor's and --batch's numbers" PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/lib/capi/python")
else()
  message(STATUS "granvisc: no Python 3 with numpy: the Python module's test is not registered")
endif()
