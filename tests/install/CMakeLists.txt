# The libraries as a third party uses them: installed into a temporary
# prefix, a small program built against them with find_package and with
# pkg-config, and run.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/RunInstall.cmake)
# packaging, not the code under test: outside the sanitizer run (-L unit), whose
# instrumented libraries an uninstrumented consumer cannot load
set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 300)
