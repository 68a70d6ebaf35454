# granvisc::shallow - the inclined-layer study on granvisc::solver1d's solver: the epsilon sweep
# over yield surfaces on worker threads and its analysis (does the yield surface matter for this
# flow?), auto's choice per epsilon, and the report (JSON and text, returned as data: the caller
# prints), and the --out folder (depth profiles as CSV and JSON, their SVG figures).
add_library(granvisc_shallow STATIC src/sweep.cpp src/auto_choice.cpp src/report.cpp src/inputs.cpp src/study.cpp
  src/profiles.cpp src/profile_figures.cpp src/outputs.cpp)
target_include_directories(granvisc_shallow PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_shallow
  PUBLIC granvisc::solver1d granvisc::io granvisc::scene nlohmann_json::nlohmann_json
  PRIVATE granvisc::plot
  PRIVATE granvisc::warnings Threads::Threads)
add_library(granvisc::shallow ALIAS granvisc_shallow)
