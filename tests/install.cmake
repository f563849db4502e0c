# Installing (cmake --install): tests/install_test.sh installs into a
# temporary prefix outside the build tree and renders a sky scene (gensky and
# the shipped skybright.cal) through rad, oconv, capict and pfilt with nothing
# but the installed files: PATH=PREFIX/bin:/usr/bin:/bin, no RAYPATH, from a
# directory outside the source tree. tests/man_pages_test.py installs too and
# checks the manual pages against the installed programs. Both write the build
# tree's install_manifest.txt, hence the lock.
find_program(CAPICT_BASH bash)
find_program(CAPICT_PYTHON3 python3)
if(CAPICT_BASH AND TARGET capict AND TARGET rad_program)
  add_test(NAME install.renders_from_prefix
           COMMAND ${CAPICT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh
                   ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} $<TARGET_FILE:tpict>)
  set_tests_properties(install.renders_from_prefix PROPERTIES TIMEOUT 120 RESOURCE_LOCK capict_install)
endif()
if(CAPICT_PYTHON3)
  add_test(NAME install.man_pages
           COMMAND ${CAPICT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/man_pages_test.py
                   ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR})
  set_tests_properties(install.man_pages PROPERTIES TIMEOUT 120 RESOURCE_LOCK capict_install)
endif()
