# granvisc::io - atomic files and staged output folders.
add_library(granvisc_io STATIC src/files.cpp)
target_include_directories(granvisc_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_io PRIVATE granvisc::warnings)
add_library(granvisc::io ALIAS granvisc_io)
