# Installs this build into a scratch prefix, builds docs/examples/example_centroid against it
# with find_package(graspbench), and checks the installed CLI loads it and passes conformance.
add_test(NAME install.out_of_tree_plugin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${PROJECT_BINARY_DIR}/install_test)
set_tests_properties(install.out_of_tree_plugin PROPERTIES LABELS install TIMEOUT 900 RUN_SERIAL ON)

# Copies an install to another prefix, deletes the first, and runs the default experiment from
# the copy in a folder outside the source tree (issue 10: relocatable install).
add_test(NAME install.relocated
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_relocated.sh ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/relocated_test)
set_tests_properties(install.relocated PROPERTIES LABELS install TIMEOUT 900 RUN_SERIAL ON)
