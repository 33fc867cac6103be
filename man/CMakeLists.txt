# Man pages: roff sources here; hsfanim-lint.1 gets its DIAGNOSTICS section
# from the catalogue at build time.
set(HSFANIM_MAN_PAGES ${CMAKE_CURRENT_SOURCE_DIR}/hsfanim.1 ${CMAKE_CURRENT_SOURCE_DIR}/hsfanim-explain.1
    ${CMAKE_CURRENT_SOURCE_DIR}/hsfanim-compile.1 ${CMAKE_CURRENT_SOURCE_DIR}/hsfanim-dump.1
    ${CMAKE_CURRENT_SOURCE_DIR}/hsfanim-play.1 ${CMAKE_CURRENT_SOURCE_DIR}/hsfanim-decompile.1
    ${CMAKE_CURRENT_SOURCE_DIR}/hsfanim-migrate.1 ${CMAKE_CURRENT_SOURCE_DIR}/hsfanim-plot.1
    ${CMAKE_CURRENT_BINARY_DIR}/hsfanim-lint.1 CACHE INTERNAL "")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/hsfanim-lint.1
  COMMAND ${CMAKE_COMMAND} -DHSFANIM=$<TARGET_FILE:hsfanim> -DIN=${CMAKE_CURRENT_SOURCE_DIR}/hsfanim-lint.1.in
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/hsfanim-lint.1 -P ${CMAKE_CURRENT_SOURCE_DIR}/generate.cmake
  DEPENDS hsfanim ${CMAKE_CURRENT_SOURCE_DIR}/hsfanim-lint.1.in ${CMAKE_CURRENT_SOURCE_DIR}/generate.cmake
  COMMENT "Generating hsfanim-lint.1")
add_custom_target(man ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/hsfanim-lint.1)

if(HSFANIM_INSTALL)
  install(FILES ${HSFANIM_MAN_PAGES} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

# The format (section 5), written by hand; tests/man checks it names every
# element and attribute of the XSD.
if(HSFANIM_INSTALL)
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/hsfanim-format.5 DESTINATION ${CMAKE_INSTALL_MANDIR}/man5)
endif()
