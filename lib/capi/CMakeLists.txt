# granvisc::c - the kernel's batch evaluation behind a C interface (granvisc.h), as a shared
# library libgranvisc_c.so, and the Python package granvisc (python/granvisc: ctypes + numpy)
# that loads it. In the build tree the package and the library sit together in
# <build>/lib/capi/python/granvisc (PYTHONPATH=<build>/lib/capi/python); `cmake --install`
# puts the library in <prefix>/lib, the header in <prefix>/include and the package in
# <prefix>/lib/granvisc/python (PYTHONPATH=<prefix>/lib/granvisc/python).
include(GNUInstallDirs)
set(GRANVISC_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR}/python/granvisc)
add_library(granvisc_c SHARED src/granvisc_c.cpp)
target_include_directories(granvisc_c PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(granvisc_c PRIVATE ${PROJECT_SOURCE_DIR}/lib/element/include)
target_link_libraries(granvisc_c PRIVATE granvisc::rheology granvisc::warnings)
target_compile_definitions(granvisc_c PRIVATE GRANVISC_VERSION="${PROJECT_VERSION}")
set_target_properties(granvisc_c PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GRANVISC_PYTHON_BUILD_DIR}
                                            CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(granvisc_c PRIVATE GRANVISC_C_BUILD)
add_library(granvisc::c ALIAS granvisc_c)
configure_file(python/granvisc/__init__.py ${GRANVISC_PYTHON_BUILD_DIR}/__init__.py COPYONLY)

install(TARGETS granvisc_c LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/granvisc.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES python/granvisc/__init__.py DESTINATION ${CMAKE_INSTALL_LIBDIR}/granvisc/python/granvisc)
