# granvisc::scene - the JSON description of a study: the schema of a subcommand's parameters
# (keys and flags derived from their declarations), the scene file read, resolution into the
# parameters' fields, the table of keys.
add_library(granvisc_scene STATIC src/keys.cpp src/resolve.cpp src/scene_file.cpp src/flag_text.cpp src/markdown.cpp
                                  src/number_text.cpp src/choice_record.cpp)
target_include_directories(granvisc_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_scene PUBLIC nlohmann_json::nlohmann_json granvisc::rheology granvisc::io PRIVATE granvisc::warnings)
add_library(granvisc::scene ALIAS granvisc_scene)
