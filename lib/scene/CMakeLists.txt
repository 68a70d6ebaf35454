# granvisc::scene - the JSON description of a study: schema, validation, resolution.
add_library(granvisc_scene STATIC src/scene.cpp src/number_text.cpp src/material_keys.cpp src/choice_record.cpp)
target_include_directories(granvisc_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_scene PUBLIC nlohmann_json::nlohmann_json granvisc::rheology PRIVATE granvisc::io granvisc::warnings)
add_library(granvisc::scene ALIAS granvisc_scene)
