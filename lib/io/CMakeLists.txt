# granvisc::io - atomic files, staged output folders, output targets checked before any work,
# user input quoted into messages, .npy and tables of numbers (CSV, JSON lines), mapped inputs,
# JSON records whose numbers carry their units.
add_library(granvisc_io STATIC src/files.cpp src/quote.cpp src/npy.cpp src/table.cpp src/stream_file.cpp src/record.cpp)
target_include_directories(granvisc_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_io PRIVATE granvisc::warnings)
add_library(granvisc::io ALIAS granvisc_io)
target_link_libraries(granvisc_io PUBLIC nlohmann_json::nlohmann_json)
