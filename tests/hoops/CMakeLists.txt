# hsfanim migrate and the HOOPS dialect: the corpus/hoops goldens (the
# migrated XML, its notes, and its playback), and the command's options.
# hsfanim_cli_test comes from tests/cli/CMakeLists.txt, which is read first.
set(hoops ${PROJECT_SOURCE_DIR}/corpus/hoops)
add_test(NAME hoops_corpus
         COMMAND ${CMAKE_COMMAND} "-DHSFANIM=$<TARGET_FILE:hsfanim>" -DCORPUS=${hoops}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${PROJECT_SOURCE_DIR}/tests/hoops/hoops_corpus.cmake)
add_test(NAME hoops_play_goldens
         COMMAND ${CMAKE_COMMAND} "-DHSFANIM=$<TARGET_FILE:hsfanim>" -DCORPUS=${hoops}
                 -DUPDATE_TARGET=update-hoops-goldens -P ${PROJECT_SOURCE_DIR}/tests/runtime/play_goldens.cmake)
set_tests_properties(hoops_play_goldens PROPERTIES DEPENDS hoops_corpus)
add_custom_target(update-hoops-goldens
  COMMAND ${CMAKE_COMMAND} "-DHSFANIM=$<TARGET_FILE:hsfanim>" -DCORPUS=${hoops} -DWORK=${CMAKE_CURRENT_BINARY_DIR}
          -DUPDATE=1 -P ${PROJECT_SOURCE_DIR}/tests/hoops/hoops_corpus.cmake
  COMMAND ${CMAKE_COMMAND} "-DHSFANIM=$<TARGET_FILE:hsfanim>" -DCORPUS=${hoops} -DUPDATE=1
          -DUPDATE_TARGET=update-hoops-goldens -P ${PROJECT_SOURCE_DIR}/tests/runtime/play_goldens.cmake
  DEPENDS hsfanim
  COMMENT "Rewriting the corpus/hoops goldens")

set(hq ${hoops}/quirks/lexical.hoops)
hsfanim_cli_test(migrate_help EXIT 0 MATCH "Usage: hsfanim migrate.*--in-place.*Exit status: 0 all migrated" ARGS migrate --help)
hsfanim_cli_test(migrate_no_input EXIT 2 MATCH "hsfanim migrate: no input files" ARGS migrate)
hsfanim_cli_test(migrate_stdout EXIT 0 MATCH "^<\\?xml version=\"1.0\" encoding=\"UTF-8\"\\?>\n<!-- a comment with <balanced> brackets is skipped whole -->\n<Animdef Name=\"tight\" TicksPerSecond=\"10\"" ARGS migrate -q ${hq})
hsfanim_cli_test(migrate_stdin EXIT 0 MATCH "<stdin>:15:33: note: Active '1.7' is read by HOOPS as 1 .MIGRATE_INTEGER_VALUE." STDIN ${hq} ARGS migrate --no-source -)
hsfanim_cli_test(migrate_json EXIT 0 MATCH "\"code\": \"MIGRATE_END_TAG\"" ARGS migrate --format=json ${hq} -o ${CMAKE_CURRENT_BINARY_DIR}/migrate_json.xml)
hsfanim_cli_test(migrate_syntax EXIT 1 MATCH "unterminated_quote.hoops:2:17: error: unterminated quoted value of 'Name' .HOOPS_SYNTAX." ARGS migrate --no-source ${hoops}/malformed/unterminated_quote.hoops)
hsfanim_cli_test(migrate_no_animdef EXIT 1 MATCH "error: no animation XML in this file" ARGS migrate ${hoops}/malformed/no_animdef.hsf)
hsfanim_cli_test(migrate_missing EXIT 3 MATCH "cannot read 'missing.hoops'" ARGS migrate missing.hoops)
hsfanim_cli_test(migrate_several_no_dir EXIT 2 MATCH "several inputs need -o DIR/" ARGS migrate ${hq} ${hoops}/writer/demo.hoops)
hsfanim_cli_test(migrate_force_alone EXIT 2 MATCH "--force needs --in-place" ARGS migrate --force ${hq})
hsfanim_cli_test(migrate_in_place_and_o EXIT 2 MATCH "--in-place and -o exclude each other" ARGS migrate --in-place -o x.xml ${hq})
hsfanim_cli_test(migrate_onto_itself EXIT 2 MATCH "is the input itself; use --in-place" ARGS migrate ${hq} -o ${hq})
hsfanim_cli_test(migrate_bad_jobs EXIT 2 MATCH "--jobs needs a number from 1 to 256" ARGS migrate -j0 ${hq})
hsfanim_cli_test(lint_hoops_dialect EXIT 1 MATCH "note: this looks like a file written by HOOPS .*convert it with 'hsfanim migrate' .XML_HOOPS_DIALECT." ARGS lint ${hoops}/writer/demo.hoops)
# -j over a directory, then --in-place with its backup, on copies.
set(mig ${CMAKE_CURRENT_BINARY_DIR}/migrate)
file(GLOB semantics_cases ${hoops}/semantics/*.hoops)
add_test(NAME cli.migrate_setup COMMAND ${CMAKE_COMMAND} -E copy_directory ${hoops}/semantics ${mig}/all)
add_test(NAME cli.migrate_setup_in COMMAND ${CMAKE_COMMAND} -E make_directory ${mig}/in)
add_test(NAME cli.migrate_setup_copy COMMAND ${CMAKE_COMMAND} -E copy ${semantics_cases} ${mig}/in)
set_tests_properties(cli.migrate_setup_copy PROPERTIES DEPENDS "cli.migrate_setup;cli.migrate_setup_in")
hsfanim_cli_test(migrate_directory EXIT 0 MATCH "notes in 9 files \\(9 checked\\)" ARGS migrate -j2 --no-source -o ${mig}/out/ ${mig}/in)
add_test(NAME cli.migrate_directory_same COMMAND ${CMAKE_COMMAND} -E compare_files ${mig}/out/squad_rotation.xml ${hoops}/semantics/squad_rotation.xml)
add_test(NAME cli.migrate_in_place_clean COMMAND ${CMAKE_COMMAND} -E rm -f ${mig}/inplace.xml.bak)
add_test(NAME cli.migrate_in_place_setup COMMAND ${CMAKE_COMMAND} -E copy ${hq} ${mig}/inplace.xml)
set_tests_properties(cli.migrate_in_place_setup PROPERTIES DEPENDS cli.migrate_in_place_clean)
hsfanim_cli_test(migrate_in_place EXIT 0 MATCH "MIGRATE_END_TAG" ARGS migrate --in-place ${mig}/inplace.xml)
add_test(NAME cli.migrate_in_place_backup COMMAND ${CMAKE_COMMAND} -E compare_files ${mig}/inplace.xml.bak ${hq})
add_test(NAME cli.migrate_in_place_result COMMAND ${CMAKE_COMMAND} -E compare_files ${mig}/inplace.xml ${hoops}/quirks/lexical.xml)
hsfanim_cli_test(migrate_in_place_backup_exists EXIT 3 MATCH "inplace.xml.bak': the backup exists .--force overwrites it." ARGS migrate --in-place ${mig}/inplace.xml)
set_tests_properties(cli.migrate_directory PROPERTIES DEPENDS cli.migrate_setup_copy)
set_tests_properties(cli.migrate_directory_same PROPERTIES DEPENDS cli.migrate_directory)
set_tests_properties(cli.migrate_in_place PROPERTIES DEPENDS cli.migrate_in_place_setup)
set_tests_properties(cli.migrate_in_place_backup cli.migrate_in_place_result cli.migrate_in_place_backup_exists
                     PROPERTIES DEPENDS cli.migrate_in_place)
set_tests_properties(cli.migrate_in_place_backup_exists PROPERTIES DEPENDS "cli.migrate_in_place_backup;cli.migrate_in_place_result")

# A migrated file plays as HOOPS, and still starts its loop after tick 0: lint --hoops (P8) keeps
# saying that HOOPS would play such a well-formed file with dead time.
hsfanim_cli_test(lint_hoops_migrated_loop EXIT 0 MATCH "loop_late_start.xml:15:15: warning: HOOPS plays this differently: a looping Timeline that starts at tick 10"
                 ARGS lint --hoops --no-source ${hoops}/semantics/loop_late_start.xml)
