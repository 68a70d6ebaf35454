# granvisc::c - the viscosity of many tensors, the element test and the solvers (granvisc_run)
# behind a C interface
# (granvisc.h), as a shared library libgranvisc_c.so, and the Python package granvisc
# (python/granvisc: ctypes + numpy) that loads it. The package and the library sit together:
# in the build tree in <build>/lib/capi/python/granvisc (PYTHONPATH=<build>/lib/capi/python),
# in a wheel (`pip install .`, pyproject.toml at the top) and after `cmake --install`, which also
# puts the library in <prefix>/lib and the header in <prefix>/include for C callers
# (install_python.cmake: where the package goes).
include(GNUInstallDirs)
set(GRANVISC_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR}/python/granvisc)
add_library(granvisc_c SHARED src/granvisc_c.cpp src/evaluate.cpp src/element.cpp src/run.cpp src/run_collapse.cpp
                              src/run_shallow.cpp)
target_include_directories(granvisc_c PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(granvisc_c PRIVATE granvisc::element granvisc::collapse granvisc::foam granvisc::shallow granvisc::scene
                                         granvisc::rheology granvisc::warnings)
# The static libraries linked into the shared one are compiled position-independent.
set_target_properties(granvisc_element granvisc_scene granvisc_io granvisc_collapse granvisc_axisym granvisc_foam
                      granvisc_plot granvisc_shallow granvisc_solver1d PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_definitions(granvisc_c PRIVATE GRANVISC_VERSION="${PROJECT_VERSION}")
set_target_properties(granvisc_c PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GRANVISC_PYTHON_BUILD_DIR}
                                            CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(granvisc_c PRIVATE GRANVISC_C_BUILD)
# A versioned soname: libgranvisc_c.so.0.2 (0.x: a minor version may change the interface, as for
# the CMake package), the file libgranvisc_c.so.0.2.0, and libgranvisc_c.so the link to it.
set_target_properties(granvisc_c PROPERTIES VERSION ${PROJECT_VERSION}
                                            SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
add_library(granvisc::c ALIAS granvisc_c)

# The package's files, copied beside the library in the build tree.
set(GRANVISC_PYTHON_FILES __init__.py _capi.py _kernel.py _element.py _run.py _fields.py py.typed)
foreach(f ${GRANVISC_PYTHON_FILES})
  configure_file(python/granvisc/${f} ${GRANVISC_PYTHON_BUILD_DIR}/${f} COPYONLY)
endforeach()

install(TARGETS granvisc_c LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/granvisc.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The Python package, where the install prefix's python3 finds it (install_python.cmake).
find_package(Python3 COMPONENTS Interpreter QUIET)
install(CODE "set(GRANVISC_PYTHON_PACKAGE \"${GRANVISC_PYTHON_BUILD_DIR}\")
              set(GRANVISC_PYTHON3 \"${Python3_EXECUTABLE}\")
              include(\"${CMAKE_CURRENT_SOURCE_DIR}/install_python.cmake\")")
