# granvisc::element - the element test of paper section 3 (one tensor, every yield surface), its
# scene keys, auto's choice for a tensor and the report (JSON and text).
add_library(granvisc_element STATIC src/element.cpp src/element_scene.cpp src/element_auto.cpp src/element_report.cpp)
target_include_directories(granvisc_element PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_element PUBLIC granvisc::rheology granvisc::scene PRIVATE granvisc::io granvisc::warnings)
add_library(granvisc::element ALIAS granvisc_element)
