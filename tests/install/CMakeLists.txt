# The installed programs and the Debian package, checked from outside (see the scripts).
add_test(NAME install.staging COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
         -DSTAGE=${CMAKE_CURRENT_BINARY_DIR}/stage -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install.staging PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300 LABELS install)
add_test(NAME install.package COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/package -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(install.package PROPERTIES TIMEOUT 600 LABELS install)
