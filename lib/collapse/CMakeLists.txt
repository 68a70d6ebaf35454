# granvisc::collapse - the description of an axisymmetric collapse, shared by granvisc::axisym
# and granvisc::foam (header-only).
add_library(granvisc_collapse INTERFACE)
target_include_directories(granvisc_collapse INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_collapse INTERFACE granvisc::rheology)
add_library(granvisc::collapse ALIAS granvisc_collapse)
