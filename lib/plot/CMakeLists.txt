# granvisc::plot - SVG figures (x-y plots, histograms, field maps) with no dependencies.
add_library(granvisc_plot STATIC src/svg.cpp)
target_include_directories(granvisc_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_plot PRIVATE granvisc::warnings)
add_library(granvisc::plot ALIAS granvisc_plot)
