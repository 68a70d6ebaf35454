# The installed package: `cmake --install` of this build tree into a fresh prefix, a small
# consumer project (consumer/) built against it with find_package(granvisc), and its
# viscosities against the installed CLI's. Installs what is built; rebuilds nothing of granvisc.
add_test(NAME "install: find_package(granvisc) consumer agrees with the CLI"
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh" "${PROJECT_BINARY_DIR}"
                 "${CMAKE_CURRENT_BINARY_DIR}/work" "${CMAKE_CURRENT_SOURCE_DIR}/consumer"
                 "${CMAKE_CXX_COMPILER}" "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties("install: find_package(granvisc) consumer agrees with the CLI"
                     PROPERTIES TIMEOUT 120)
