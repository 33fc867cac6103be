# The man pages: groff finds nothing to warn about, and every option that
# --help lists is documented.
find_program(GROFF groff REQUIRED)
function(hsfanim_man_test page command)
  add_test(NAME man.${page}
           COMMAND ${CMAKE_COMMAND} -DPAGE=${ARGN} -DHSFANIM=$<TARGET_FILE:hsfanim> "-DCOMMAND=${command}"
                   -DGROFF=${GROFF} -P ${PROJECT_SOURCE_DIR}/tests/cmake/check_man.cmake)
endfunction()
hsfanim_man_test(hsfanim "" ${PROJECT_SOURCE_DIR}/man/hsfanim.1)
hsfanim_man_test(hsfanim-explain explain ${PROJECT_SOURCE_DIR}/man/hsfanim-explain.1)
hsfanim_man_test(hsfanim-lint lint ${PROJECT_BINARY_DIR}/man/hsfanim-lint.1)
hsfanim_man_test(hsfanim-compile compile ${PROJECT_SOURCE_DIR}/man/hsfanim-compile.1)
hsfanim_man_test(hsfanim-dump dump ${PROJECT_SOURCE_DIR}/man/hsfanim-dump.1)
hsfanim_man_test(hsfanim-play play ${PROJECT_SOURCE_DIR}/man/hsfanim-play.1)
add_test(NAME man.hsfanim-format
         COMMAND ${CMAKE_COMMAND} -DPAGE=${PROJECT_SOURCE_DIR}/man/hsfanim-format.5
                 -DXSD=${PROJECT_SOURCE_DIR}/schema/hsfanim.xsd -DGROFF=${GROFF}
                 -P ${PROJECT_SOURCE_DIR}/tests/man/check_format_page.cmake)
hsfanim_man_test(hsfanim-decompile decompile ${PROJECT_SOURCE_DIR}/man/hsfanim-decompile.1)
hsfanim_man_test(hsfanim-migrate migrate ${PROJECT_SOURCE_DIR}/man/hsfanim-migrate.1)
hsfanim_man_test(hsfanim-plot plot ${PROJECT_SOURCE_DIR}/man/hsfanim-plot.1)
