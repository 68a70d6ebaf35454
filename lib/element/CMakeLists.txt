# granvisc::element - the element test of paper section 3 (one tensor, every yield surface), its
# scene keys, auto's choice for a tensor, the report (JSON and text), tables of tensors (--batch)
# and the geometry of Fig. 3 (the deviatoric plane).
add_library(granvisc_element STATIC src/element.cpp src/element_scene.cpp src/element_auto.cpp src/element_report.cpp
                                     src/batch_table.cpp src/deviatoric_plane.cpp)
target_include_directories(granvisc_element PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_element PUBLIC granvisc::rheology granvisc::scene granvisc::io PRIVATE granvisc::warnings)
add_library(granvisc::element ALIAS granvisc_element)
