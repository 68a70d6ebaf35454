# The granvisc command: per subcommand, its scene keys bound to library structs, the call of the
# library and the printing (setup_x, run_x); no physics.
# Everything but main() is the library granvisc_cli, so that tests can run the command in-process
# (entry.hpp: granvisc::app::run).
add_library(granvisc_cli STATIC
  entry.cpp
  cli_common.cpp
  element.cpp
  element_batch.cpp
  completion.cpp
  element_figure.cpp
  scene_cli.cpp
  stop_signals.cpp
)
target_include_directories(granvisc_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granvisc_cli PUBLIC
  granvisc::rheology granvisc::element granvisc::plot granvisc::io
  CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE granvisc::warnings)
target_compile_definitions(granvisc_cli PRIVATE GRANVISC_VERSION="${PROJECT_VERSION}")
target_sources(granvisc_cli PRIVATE collapse.cpp collapse_openfoam.cpp collapse_sweep.cpp)
target_link_libraries(granvisc_cli PUBLIC granvisc::collapse)
target_link_libraries(granvisc_cli PUBLIC granvisc::foam)
target_sources(granvisc_cli PRIVATE shallow.cpp shallow_figure.cpp)
target_link_libraries(granvisc_cli PUBLIC granvisc::shallow)

add_executable(granvisc main.cpp)
target_link_libraries(granvisc PRIVATE granvisc_cli granvisc::warnings)
install(TARGETS granvisc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The JSON schemas of the --json documents and of shallow --out's profiles.json.
install(DIRECTORY schemas/ DESTINATION ${CMAKE_INSTALL_DATADIR}/granvisc/schemas FILES_MATCHING PATTERN "*.json")
# The shell completions, generated at install time by the built command itself (`granvisc
# completion bash|zsh`), where bash-completion and zsh look for them.
set(granvisc_completions ${CMAKE_CURRENT_BINARY_DIR}/completions)
install(CODE "
  file(MAKE_DIRECTORY \"${granvisc_completions}\")
  foreach(shell bash zsh)
    execute_process(COMMAND \"$<TARGET_FILE:granvisc>\" completion \${shell}
                    OUTPUT_FILE \"${granvisc_completions}/\${shell}\" RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR \"granvisc completion \${shell} failed (\${rc})\")
    endif()
  endforeach()")
install(FILES ${granvisc_completions}/bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME granvisc)
install(FILES ${granvisc_completions}/zsh DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions RENAME _granvisc)
