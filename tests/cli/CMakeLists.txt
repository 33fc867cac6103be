# The command line, through ctest: exit statuses and messages.
# hsfanim_cli_test(NAME EXIT status [MATCH re] [NOMATCH re] [STDIN file] ARGS args...)
function(hsfanim_cli_test name)
  cmake_parse_arguments(T "" "EXIT;MATCH;NOMATCH;STDIN" "ARGS" ${ARGN})
  set(defs -DEXIT=${T_EXIT})
  if(DEFINED T_MATCH)
    list(APPEND defs "-DMATCH=${T_MATCH}")
  endif()
  if(DEFINED T_NOMATCH)
    list(APPEND defs "-DNOMATCH=${T_NOMATCH}")
  endif()
  if(DEFINED T_STDIN)
    list(APPEND defs "-DSTDIN=${T_STDIN}")
  endif()
  string(REPLACE ";" "|" args "${T_ARGS}")
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DPROG=$<TARGET_FILE:hsfanim>" "-DARGS=${args}" ${defs}
                   -P ${PROJECT_SOURCE_DIR}/tests/cmake/expect.cmake
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)

hsfanim_cli_test(no_arguments EXIT 2 MATCH "Usage: hsfanim COMMAND")
hsfanim_cli_test(help EXIT 0 MATCH "Commands:.*lint" ARGS --help)
hsfanim_cli_test(version EXIT 0 MATCH "^hsfanim [0-9]+\\.[0-9]+\\.[0-9]+" ARGS --version)
hsfanim_cli_test(unknown_command EXIT 2 MATCH "unknown command 'frobnicate'" ARGS frobnicate)

hsfanim_cli_test(lint_help EXIT 0 MATCH "Exit status: 0 no errors, 1 errors in the input, 2 usage error" ARGS lint --help)
hsfanim_cli_test(lint_no_input EXIT 2 MATCH "hsfanim lint: no input files" ARGS lint)
hsfanim_cli_test(lint_unknown_option EXIT 2 MATCH "unknown option '--frob'" ARGS lint --frob x.xml)
hsfanim_cli_test(lint_missing_value EXIT 2 MATCH "option '--max-issues' needs a value" ARGS lint --max-issues)
hsfanim_cli_test(lint_bad_format EXIT 2 MATCH "unknown format 'yaml'" ARGS lint --format=yaml ok.xml)
hsfanim_cli_test(lint_bad_ignore EXIT 2 MATCH "unknown diagnostic code 'NOPE'" ARGS lint --ignore NOPE ok.xml)
hsfanim_cli_test(lint_bad_severity EXIT 2 MATCH "--severity needs CODE=error.warning.note" ARGS lint --severity TICK_NEGATIVE=loud ok.xml)
hsfanim_cli_test(lint_bad_jobs EXIT 2 MATCH "--jobs needs a number from 1 to 256" ARGS lint -j0 ok.xml)
hsfanim_cli_test(lint_missing_file EXIT 3 MATCH "error: cannot read 'missing.xml': No such file or directory .IO_CANNOT_READ." ARGS lint missing.xml)
hsfanim_cli_test(lint_directory EXIT 1 MATCH "3 errors, 1 warning, 0 notes in 3 files \\(4 checked\\)" ARGS lint ${data})
hsfanim_cli_test(lint_ok EXIT 0 NOMATCH "." ARGS lint ${data}/ok.xml)
hsfanim_cli_test(lint_stdin EXIT 1 MATCH "<stdin>:3:[0-9]+: error: .*TICK_NOT_INCREASING" STDIN ${data}/bad_ticks.xml ARGS lint -)
hsfanim_cli_test(lint_errors_exit_1 EXIT 1 MATCH "bad_ticks.xml:3:[0-9]+: error: tick 5 does not come after tick 10 .TICK_NOT_INCREASING." ARGS lint data/bad_ticks.xml)
hsfanim_cli_test(lint_ignore EXIT 0 ARGS lint --ignore TICK_NOT_INCREASING data/bad_ticks.xml)
hsfanim_cli_test(lint_severity_override EXIT 0 MATCH "warning: tick 5" ARGS lint --severity TICK_NOT_INCREASING=warning data/bad_ticks.xml)
hsfanim_cli_test(lint_werror EXIT 1 MATCH "error: unknown attribute 'Colour'" ARGS lint -Werror data/unknown_attribute.xml)
hsfanim_cli_test(lint_warning_exit_0 EXIT 0 MATCH "warning: unknown attribute .Colour. on .Animation. .UNKNOWN_ATTRIBUTE." ARGS lint data/unknown_attribute.xml)
hsfanim_cli_test(lint_json EXIT 1 MATCH "\"code\": \"TICK_NOT_INCREASING\"" ARGS lint --format=json data/bad_ticks.xml)
hsfanim_cli_test(lint_sarif EXIT 1 MATCH "\"version\": \"2.1.0\".*\"ruleId\": \"TICK_NOT_INCREASING\"" ARGS lint --format=sarif data/bad_ticks.xml)
hsfanim_cli_test(lint_quiet EXIT 1 NOMATCH "." ARGS lint -q data/bad_ticks.xml)
hsfanim_cli_test(lint_caret EXIT 1 MATCH "    3 \\|   0 10 5 20\n      \\|        \\^" ARGS lint --color=never data/bad_ticks.xml)
hsfanim_cli_test(lint_max_issues EXIT 1 MATCH "1 more not shown" ARGS lint --max-issues 1 data/two_errors.xml)

hsfanim_cli_test(explain_code EXIT 0 MATCH "TICK_NOT_INCREASING \\(error, semantic\\)" ARGS explain TICK_NOT_INCREASING)
hsfanim_cli_test(explain_list EXIT 0 MATCH "KEYS_NOT_MULTIPLE +error" ARGS explain --list)
hsfanim_cli_test(explain_unknown EXIT 2 MATCH "unknown code 'NOPE'" ARGS explain NOPE)

# compile and dump. Outputs go to the build tree; a setup fixture empties it,
# so "no output was written" can be checked by a later dump of the path.
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
add_test(NAME cli.compile_setup COMMAND ${CMAKE_COMMAND} -E rm -rf ${out})
add_test(NAME cli.compile_setup_dir COMMAND ${CMAKE_COMMAND} -E make_directory ${out})
set_tests_properties(cli.compile_setup cli.compile_setup_dir PROPERTIES FIXTURES_SETUP compile_out)
set_tests_properties(cli.compile_setup_dir PROPERTIES DEPENDS cli.compile_setup)
# hsfanim_compile_test(NAME [AFTER test] ...): hsfanim_cli_test using the output fixture;
# AFTER names the test that writes what this one reads, as a fixture, so that
# ctest -R NAME runs that one first too.
function(hsfanim_compile_test name)
  cmake_parse_arguments(C "" "AFTER" "" ${ARGN})
  hsfanim_cli_test(${name} ${C_UNPARSED_ARGUMENTS})
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED compile_out)
  if(C_AFTER)
    set_tests_properties(cli.${C_AFTER} PROPERTIES FIXTURES_SETUP written_by_${C_AFTER})
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED "compile_out;written_by_${C_AFTER}")
  endif()
endfunction()

hsfanim_cli_test(help_lists_compile EXIT 0 MATCH "compile .*dump" ARGS --help)
hsfanim_cli_test(compile_help EXIT 0 MATCH "Usage: hsfanim compile .*--check.*Exit status: 0 all compiled" ARGS compile --help)
hsfanim_cli_test(compile_no_input EXIT 2 MATCH "hsfanim compile: no input files" ARGS compile -o x.hsfa)
hsfanim_cli_test(compile_no_output EXIT 2 MATCH "no output: give -o FILE.hsfa" ARGS compile data/ok.xml)
hsfanim_cli_test(compile_bad_jobs EXIT 2 MATCH "--jobs needs a number from 1 to 256" ARGS compile -j 0 --check data/ok.xml)
hsfanim_cli_test(compile_output_is_input EXIT 2 MATCH "output 'data/ok.xml' is the input itself" ARGS compile data/ok.xml -o data/ok.xml)
hsfanim_cli_test(compile_several_to_file EXIT 2 MATCH "must be a directory .* for several inputs" ARGS compile data/ok.xml data/bad_ticks.xml -o x.hsfa)
hsfanim_cli_test(compile_same_stem EXIT 2 MATCH "would both be compiled to" ARGS compile -o ${out}/dup/ data/ok.xml ${data}/ok.xml)
hsfanim_cli_test(compile_missing_input EXIT 3 MATCH "cannot read 'missing.xml'.*IO_CANNOT_READ" ARGS compile --check missing.xml)
hsfanim_cli_test(compile_unwritable EXIT 3 MATCH "ok.xml: error: cannot write 'data/ok.xml/x.hsfa': Not a directory .IO_CANNOT_WRITE." ARGS compile data/ok.xml -o data/ok.xml/x.hsfa)
hsfanim_cli_test(compile_check_ok EXIT 0 NOMATCH "." ARGS compile --check data/ok.xml)
hsfanim_cli_test(compile_check_invalid EXIT 1 MATCH "TICK_NOT_INCREASING" ARGS compile --check data/bad_ticks.xml)
# The diagnostics are lint's, caret and summary included.
hsfanim_cli_test(compile_prints_as_lint EXIT 1 MATCH "bad_ticks.xml:3:[0-9]+: error: tick 5 does not come after tick 10 .TICK_NOT_INCREASING.\n    3 \\|   0 10 5 20\n      \\|        \\^.*1 error, 0 warnings, 0 notes in 1 file \\(1 checked\\)" ARGS compile --check --color=never data/bad_ticks.xml)
hsfanim_cli_test(compile_werror EXIT 1 MATCH "error: unknown attribute 'Colour'" ARGS compile --check -Werror data/unknown_attribute.xml)

hsfanim_compile_test(compile_ok EXIT 0 NOMATCH "." ARGS compile data/ok.xml -o ${out}/ok.hsfa)
hsfanim_compile_test(dump_compiled AFTER compile_ok EXIT 0
  MATCH "\"file_identifier\": \"HSFA\",\n  \"format_version\": {\"major\": 1, \"minor\": 0},\n  \"name\": \"ok\".*\"axis\": {\"x\": 0.0, \"y\": 1.0, \"z\": 0.0}"
  ARGS dump ${out}/ok.hsfa)
hsfanim_compile_test(compile_invalid EXIT 1 MATCH "TICK_NOT_INCREASING" ARGS compile data/bad_ticks.xml -o ${out}/bad.hsfa)
hsfanim_compile_test(compile_invalid_wrote_nothing AFTER compile_invalid EXIT 3 MATCH "cannot read" ARGS dump ${out}/bad.hsfa)
hsfanim_compile_test(compile_check EXIT 0 ARGS compile --check data/ok.xml -o ${out}/check.hsfa)
hsfanim_compile_test(compile_check_wrote_nothing AFTER compile_check EXIT 3 MATCH "cannot read" ARGS dump ${out}/check.hsfa)
hsfanim_compile_test(compile_directory EXIT 1 MATCH "3 errors, 1 warning, 0 notes in 3 files \\(4 checked\\)" ARGS compile -j 2 -o ${out}/all/ ${data})
hsfanim_compile_test(compile_directory_wrote_valid AFTER compile_directory EXIT 0 MATCH "\"name\": \"a\"" ARGS dump ${out}/all/unknown_attribute.hsfa)
hsfanim_compile_test(compile_directory_skipped_invalid AFTER compile_directory EXIT 3 MATCH "cannot read" ARGS dump ${out}/all/two_errors.hsfa)

hsfanim_cli_test(dump_help EXIT 0 MATCH "Usage: hsfanim dump" ARGS dump --help)
hsfanim_cli_test(dump_no_input EXIT 2 MATCH "needs exactly one input file" ARGS dump)
hsfanim_cli_test(dump_xml EXIT 0 MATCH "\"ticks\": \\[0, 10\\]" ARGS dump data/ok.xml)
hsfanim_cli_test(dump_invalid_xml EXIT 1 MATCH "TICK_NOT_INCREASING" ARGS dump data/bad_ticks.xml)
hsfanim_cli_test(dump_garbage EXIT 1 MATCH "not_hsfa.bin: not an .hsfa file \\(its identifier is" ARGS dump data/not_hsfa.bin)
hsfanim_cli_test(dump_corrupt EXIT 1 MATCH "corrupt.hsfa: not a valid .hsfa file: the FlatBuffers verifier refuses it" ARGS dump data/corrupt.hsfa)
hsfanim_cli_test(dump_damaged EXIT 1 MATCH "damaged.hsfa: the .hsfa file is damaged: its checksum does not match" ARGS dump data/damaged.hsfa)
hsfanim_cli_test(dump_truncated EXIT 1 MATCH "truncated.hsfa: not a complete .hsfa file: its integrity trailer is missing" ARGS dump data/truncated.hsfa)
hsfanim_cli_test(dump_short EXIT 1 MATCH "not an .hsfa file \\(0 bytes\\)" ARGS dump --max-file-size 1000000 /dev/null)

# hsfanim play (runtime-min): JSON lines per tick, the table, refusals.
set(corpus ${PROJECT_SOURCE_DIR}/corpus/valid)
hsfanim_cli_test(play_help EXIT 0 MATCH "Usage: hsfanim play.*--events FILE" ARGS play --help)
hsfanim_cli_test(play_no_input EXIT 2 MATCH "needs exactly one input file" ARGS play)
hsfanim_cli_test(play_bad_format EXIT 2 MATCH "unknown format 'yaml'" ARGS play --format=yaml data/ok.xml)
hsfanim_cli_test(play_bad_tick EXIT 2 MATCH "--at needs ticks" ARGS play --at 1,x data/ok.xml)
hsfanim_cli_test(play_xml EXIT 0
  MATCH "^\\{\"tick\": 0, \"seconds\": 0, \"targets\": \\{\"SPATH:MODEL/wheel\": \\{\"translation\": \\[0, 0, 0\\], \"rotation\": \\[0, 0, 0, 1\\].*\n\\{\"tick\": 5, \"seconds\": 0.5, .*\"rotation\": \\[0, 1, 0, 0\\]"
  ARGS play data/ok.xml --at 0,5)
hsfanim_cli_test(play_range EXIT 0 MATCH "\"tick\": 2,.*\"tick\": 4,.*\"tick\": 6," NOMATCH "\"tick\": 3," ARGS play data/ok.xml --from 2 --to 6 --step 2)
hsfanim_cli_test(play_table EXIT 0 MATCH "tick 5 \\(0.5 s\\)\n  SPATH:MODEL/wheel  t=\\[0,0,0\\]" ARGS play --format=table --at 5 data/ok.xml)
hsfanim_cli_test(play_events EXIT 0 MATCH "\"open_lid\": \\{\"running\": true, \"finished\": false, \"position\": 2\\}"
  ARGS play ${corpus}/sensors/click.xml --events ${corpus}/sensors/click.events --at 7)
hsfanim_cli_test(play_no_events_no_click EXIT 0 MATCH "\"open_lid\": \\{\"running\": false, \"finished\": false, \"position\": 0\\}"
  ARGS play ${corpus}/sensors/click.xml --at 7)
hsfanim_cli_test(play_invalid_xml EXIT 1 MATCH "TICK_NOT_INCREASING" ARGS play data/bad_ticks.xml)
hsfanim_cli_test(play_garbage EXIT 1 MATCH "not_hsfa.bin: not an .hsfa file: its identifier is not 'HSFA' \\[bad_identifier\\]" ARGS play data/not_hsfa.bin)
hsfanim_cli_test(play_corrupt EXIT 1 MATCH "corrupt.hsfa: .*\\[malformed\\]" ARGS play data/corrupt.hsfa)
hsfanim_cli_test(play_damaged EXIT 1 MATCH "damaged.hsfa: .*\\[damaged\\]" ARGS play data/damaged.hsfa)
hsfanim_cli_test(play_truncated EXIT 1 MATCH "truncated.hsfa: .*\\[truncated\\]" ARGS play data/truncated.hsfa)
hsfanim_cli_test(play_missing EXIT 3 MATCH "cannot read 'missing.hsfa'" ARGS play missing.hsfa)

# hsfanim decompile: a compiled file back to XML that compiles to the same bytes.
# Fixtures chain the steps, so that any subset of these tests runs on its own:
# decompile_input compiles data/ok.xml, decompiled decompiles it to a file,
# recompiled compiles that file again.
set(decompile_in ${out}/decompile_in.hsfa)
# hsfanim_decompile_test(NAME [NEEDS fixture] [GIVES fixture] ...): hsfanim_cli_test in that chain.
function(hsfanim_decompile_test name)
  cmake_parse_arguments(D "" "GIVES;NEEDS" "" ${ARGN})
  hsfanim_cli_test(${name} ${D_UNPARSED_ARGUMENTS})
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED "compile_out;${D_NEEDS}")
  if(D_GIVES)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_SETUP ${D_GIVES})
  endif()
endfunction()

hsfanim_cli_test(help_lists_decompile EXIT 0 MATCH "dump .*decompile .*play" ARGS --help)
hsfanim_cli_test(decompile_help EXIT 0
  MATCH "Usage: hsfanim decompile \\[OPTIONS\\] FILE.hsfa.*-o, --output PATH.*--max-file-size BYTES.*Exit status: 0 written, 1 not a valid .hsfa file"
  ARGS decompile --help)
hsfanim_cli_test(decompile_no_input EXIT 2 MATCH "hsfanim decompile: needs exactly one input file" ARGS decompile)
hsfanim_cli_test(decompile_two_inputs EXIT 2 MATCH "needs exactly one input file" ARGS decompile data/corrupt.hsfa data/damaged.hsfa)
hsfanim_cli_test(decompile_unknown_option EXIT 2 MATCH "unknown option '--frob'" ARGS decompile --frob data/corrupt.hsfa)
hsfanim_cli_test(decompile_missing_value EXIT 2 MATCH "option '--output' needs a value" ARGS decompile data/corrupt.hsfa --output)
hsfanim_cli_test(decompile_bad_max EXIT 2 MATCH "--max-file-size needs a number of bytes" ARGS decompile --max-file-size lots data/corrupt.hsfa)
hsfanim_cli_test(decompile_missing EXIT 3 MATCH "hsfanim decompile: cannot read 'missing.hsfa': No such file or directory" ARGS decompile missing.hsfa)
hsfanim_cli_test(decompile_too_large EXIT 3 MATCH "cannot read 'data/corrupt.hsfa': larger than the limit of 10 bytes" ARGS decompile --max-file-size 10 data/corrupt.hsfa)
hsfanim_cli_test(decompile_corrupt EXIT 1 MATCH "hsfanim decompile: data/corrupt.hsfa: .*\\[malformed\\]" ARGS decompile data/corrupt.hsfa)
hsfanim_cli_test(decompile_damaged EXIT 1 MATCH "hsfanim decompile: data/damaged.hsfa: .*checksum.*\\[damaged\\]" ARGS decompile data/damaged.hsfa)
hsfanim_cli_test(decompile_truncated EXIT 1 MATCH "hsfanim decompile: data/truncated.hsfa: .*\\[truncated\\]" ARGS decompile data/truncated.hsfa)
hsfanim_cli_test(decompile_garbage EXIT 1 MATCH "not_hsfa.bin: .*\\[bad_identifier\\]" ARGS decompile data/not_hsfa.bin)
hsfanim_cli_test(decompile_xml_input EXIT 1 MATCH "ok.xml: .*\\[bad_identifier\\]" ARGS decompile data/ok.xml)
hsfanim_decompile_test(decompile_corrupt_to_file EXIT 1 MATCH "\\[malformed\\]" GIVES decompile_refused
  ARGS decompile data/corrupt.hsfa -o ${out}/corrupt.xml)
hsfanim_decompile_test(decompile_corrupt_wrote_nothing NEEDS decompile_refused EXIT 3 MATCH "cannot read"
  ARGS lint ${out}/corrupt.xml)
hsfanim_decompile_test(decompile_input EXIT 0 NOMATCH "." GIVES decompile_input ARGS compile data/ok.xml -o ${decompile_in})
hsfanim_decompile_test(decompile_stdout NEEDS decompile_input EXIT 0
  MATCH "^<\\?xml version=\"1.0\" encoding=\"UTF-8\"\\?>\n<Animdef Name=\"ok\" TicksPerSecond=\"10\">\n  <Animation Name=\"spin\" Target=\"SPATH:MODEL/wheel\">\n    <Timeline>0 10</Timeline>\n    <AxisRotInterpolator Modifiers=\"\\[v 0 1 0\\]\">0 360</AxisRotInterpolator>\n  </Animation>\n</Animdef>\n$"
  ARGS decompile ${decompile_in})
hsfanim_decompile_test(decompile_dash NEEDS decompile_input EXIT 0 MATCH "^<\\?xml .*</Animdef>\n$" ARGS decompile ${decompile_in} -o -)
hsfanim_decompile_test(decompile_stdin NEEDS decompile_input EXIT 0 MATCH "<Animdef Name=\"ok\"" STDIN ${decompile_in} ARGS decompile -)
hsfanim_decompile_test(decompile_output_is_input NEEDS decompile_input EXIT 2 MATCH "output '.*decompile_in.hsfa' is the input itself"
  ARGS decompile ${decompile_in} -o ${decompile_in})
hsfanim_decompile_test(decompile_unwritable NEEDS decompile_input EXIT 3
  MATCH "hsfanim decompile: cannot write 'data/ok.xml/x.xml': Not a directory" ARGS decompile ${decompile_in} -o data/ok.xml/x.xml)
hsfanim_decompile_test(decompile_file NEEDS decompile_input GIVES decompiled EXIT 0 NOMATCH "."
  ARGS decompile ${decompile_in} -o ${out}/decompiled.xml)
hsfanim_decompile_test(decompile_file_lints NEEDS decompiled EXIT 0 NOMATCH "." ARGS lint ${out}/decompiled.xml)
hsfanim_decompile_test(decompile_recompile NEEDS decompiled GIVES recompiled EXIT 0 NOMATCH "."
  ARGS compile ${out}/decompiled.xml -o ${out}/recompiled.hsfa)
add_test(NAME cli.decompile_recompiled_same COMMAND ${CMAKE_COMMAND} -E compare_files ${decompile_in} ${out}/recompiled.hsfa)
set_tests_properties(cli.decompile_recompiled_same PROPERTIES FIXTURES_REQUIRED "compile_out;recompiled")

# compile --quantize, --max-error, --stats (schema/hsfanim.fbs "Quantized keys").
hsfanim_cli_test(compile_quantize_bits_zero EXIT 2 MATCH "--quantize=BITS needs a number of bits from 1 to 16, not '0'" ARGS compile --check --quantize=0 data/ok.xml)
hsfanim_cli_test(compile_quantize_bits_17 EXIT 2 MATCH "--quantize=BITS needs a number of bits from 1 to 16, not '17'" ARGS compile --check --quantize=17 data/ok.xml)
hsfanim_cli_test(compile_quantize_bits_text EXIT 2 MATCH "--quantize=BITS needs a number of bits from 1 to 16, not 'x'" ARGS compile --check --quantize=x data/ok.xml)
hsfanim_cli_test(compile_quantize_bits_empty EXIT 2 MATCH "--quantize=BITS needs a number of bits from 1 to 16, not ''" ARGS compile --check --quantize= data/ok.xml)
hsfanim_cli_test(compile_max_error_needs_quantize EXIT 2 MATCH "--max-error needs --quantize" ARGS compile --check --max-error=0.1 data/ok.xml)
hsfanim_cli_test(compile_max_error_negative EXIT 2 MATCH "--max-error needs a finite number >= 0, not '-1'" ARGS compile --check --quantize --max-error=-1 data/ok.xml)
hsfanim_cli_test(compile_max_error_nan EXIT 2 MATCH "--max-error needs a finite number >= 0, not 'nan'" ARGS compile --check --quantize --max-error nan data/ok.xml)
hsfanim_cli_test(compile_max_error_missing EXIT 2 MATCH "option '--max-error' needs a value" ARGS compile --check --quantize data/ok.xml --max-error)
hsfanim_cli_test(compile_stats_json EXIT 2 MATCH "--stats prints a table to standard output" ARGS compile --check --stats --format=json data/ok.xml)
hsfanim_cli_test(compile_help_quantize EXIT 0 MATCH "--quantize=BITS.*--max-error E.*--stats" ARGS compile --help)
hsfanim_cli_test(compile_stats_exact EXIT 0
  MATCH "^data/ok.xml \\(not written\\): [0-9]+ bytes, format 1.[02]\n  section +bytes +%\n  header +[0-9]+ +[0-9.]+\n  strings .*\n  targets .*\n  timelines .*\n  keys, floats +[0-9]+ .*\n  keys, decimal +[0-9]+ .*\n  keys, quantized +0 +0.0\n  interpolators, other .*\n  animations .*\n  sensors .*\n  trailer +12 .*\n  total +[0-9]+ +100.0\n$"
  ARGS compile --check --stats data/ok.xml)
hsfanim_cli_test(compile_stats_quantized EXIT 0
  MATCH "squad.xml \\(not written\\): [0-9]+ bytes, format 1.1\n.*  keys, quantized +[1-9][0-9]* .*  tracks: 2 of 2 quantized \\(bits <= 16\\); their key data 112 -> [0-9]+ bytes\n  interpolator  kind +keys  bits  max error +key bytes  animation\n +[01]  QuatRot +[34] +[0-9]+  [0-9.e-]+ deg +[0-9]+  [a-z_]+\n +[01]  QuatRot"
  ARGS compile --check --quantize --stats ${corpus}/quaternion/squad.xml)
hsfanim_cli_test(compile_stats_exact_tracks EXIT 0
  MATCH "tracks: 0 of 2 quantized \\(bits <= 4, max error 0.5\\).*Pos +4 +-  exact \\(not smaller\\) +tick"
  ARGS compile --check --quantize=4 --max-error=0.5 --stats ${corpus}/position/discrete.xml)
hsfanim_compile_test(compile_quantize EXIT 0 NOMATCH "." ARGS compile --quantize ${corpus}/quaternion/squad.xml -o ${out}/squad_q.hsfa)
hsfanim_compile_test(compile_quantize_dump AFTER compile_quantize EXIT 0
  MATCH "\"minor\": 1\\}.*\"values\": \\[\\],.*\"quant_bits\": [1-9][0-9]*,\n +\"quant_min\": \\[\\],\n +\"quant_step\": \\[\\],\n +\"quant_keys\": \\[[0-9, ]+\\],\n +\"dec_digits\": 0,\n +\"dec_base\": \\[\\],\n +\"dec_bits\": \\[\\],\n +\"dec_keys\": \\[\\],\n +\"decoded_values\": \\[[-0-9., e]+\\]"
  ARGS dump ${out}/squad_q.hsfa)
hsfanim_compile_test(compile_quantize_plays AFTER compile_quantize EXIT 0 MATCH "\"tick\": 10, .*\"SPATH:MODEL/rig/head\": .\"translation\": .0, 0, 0., \"rotation\": .0, 0.38" ARGS play --at 0,10 ${out}/squad_q.hsfa)
hsfanim_compile_test(compile_quantize_stats_written EXIT 0 MATCH "squad.xml -> .*squad_q2.hsfa: [0-9]+ bytes, format 1.1" ARGS compile --quantize --max-error=0.01 --stats ${corpus}/quaternion/squad.xml -o ${out}/squad_q2.hsfa)

# corpus/examples, which the README's demo runs: no diagnostic at all, and they compile.
set(examples ${PROJECT_SOURCE_DIR}/corpus/examples)
hsfanim_cli_test(examples_lint_clean EXIT 0 NOMATCH "." ARGS lint -Werror ${examples})
hsfanim_cli_test(examples_compile EXIT 0 NOMATCH "." ARGS compile --check -Werror ${examples})
hsfanim_cli_test(examples_button_click EXIT 0 MATCH "\"tick\": 30, .*\"SPATH:MODEL/yard/gate\": .\"translation\": .0, 2, 0.*\"open\": .\"running\": false, \"finished\": true"
  ARGS play ${examples}/button.xml --events ${examples}/button.events --at 30)

# ---- hsfanim plot -----------------------------------------------------------------------------
# The SVG of the examples: well-formed (xmllint), with the panels, keyframes, cycles and
# annotations expected; the button (with its click) byte for byte as tests/plot/button.svg; the
# README's picture (docs/plot-door.svg) current; and rendered by librsvg to a PNG of the SVG's size.
set(plot_dir ${PROJECT_SOURCE_DIR}/tests/plot)
set(plot_out ${CMAKE_CURRENT_BINARY_DIR}/plot)
file(MAKE_DIRECTORY ${plot_out})
# hsfanim_plot_test(NAME ARGS "a|b" [COUNTS "N:xpath|..."] [GOLDEN file]): tests/plot/check_svg.cmake.
function(hsfanim_plot_test name)
  cmake_parse_arguments(P "" "ARGS;COUNTS;GOLDEN" "" ${ARGN})
  set(defs "")
  if(P_GOLDEN)
    list(APPEND defs -DGOLDEN=${P_GOLDEN})
  endif()
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DHSFANIM=$<TARGET_FILE:hsfanim>" "-DARGS=${P_ARGS}" -DOUT=${plot_out}/${name}.svg
                   -DXMLLINT=${XMLLINT} "-DCOUNTS=${P_COUNTS}" ${defs} -P ${plot_dir}/check_svg.cmake)
endfunction()
set(panel "//*[local-name()='g' and @class='panel']")
hsfanim_plot_test(plot_door ARGS "${examples}/door.xml"
  COUNTS "1:${panel}|1:${panel}[@data-target='SPATH:MODEL/house/front_door' and @data-channel='rotation']|3:${panel}//*[@class='series']|15:${panel}//*[@class='key']|2:${panel}//*[@class='cycle']|3:${panel}//*[@class='cycle-boundary']|1:${panel}//*[text()='backward passes']|0:${panel}//*[@class='annotation']")
hsfanim_plot_test(plot_button_events ARGS "${examples}/button.xml|--events|${examples}/button.events"
  COUNTS "2:${panel}|1:${panel}[@data-target='SPATH:MODEL/panel/button' and @data-channel='position']|1:${panel}[@data-target='SPATH:MODEL/yard/gate' and @data-channel='position']|9:${panel}[@data-target='SPATH:MODEL/panel/button']//*[@class='key']|6:${panel}[@data-target='SPATH:MODEL/yard/gate']//*[@class='key']|1:${panel}[@data-target='SPATH:MODEL/yard/gate']//*[local-name()='circle' and @class='key' and @cx='760' and @cy='352.82']|3:${panel}[@data-target='SPATH:MODEL/yard/gate']//*[local-name()='circle' and @class='key' and @cx='326.67' and @cy='489.18']|0:${panel}//*[@class='cycle']|1://*[@class='annotation' and @data-kind='event' and @data-tick='2']|1://*[@class='annotation' and @data-kind='start' and @data-tick='2']|1://*[@class='annotation' and @data-kind='start' and @data-tick='10']|1://*[@class='title' and text()='button.xml']"
  GOLDEN ${plot_dir}/button.svg)
# Without the click nothing starts: the panels are flat and there is no lane.
hsfanim_plot_test(plot_button_no_events ARGS "${examples}/button.xml|--to|30"
  COUNTS "2:${panel}|0://*[@class='annotation']|0:${panel}//*[@class='key']")
hsfanim_plot_test(plot_door_picture ARGS "${examples}/door.xml" COUNTS "1:${panel}" GOLDEN ${PROJECT_SOURCE_DIR}/docs/plot-door.svg)
hsfanim_plot_test(plot_wheels_one_animation ARGS "${examples}/wheels.xml|--animation|car/spin|--from|10|--to|20"
  COUNTS "1:${panel}|1:${panel}[@data-target='SPATH:MODEL/car/wheel_fl' and @data-channel='rotation']|0:${panel}//*[@class='key']")
hsfanim_plot_test(plot_morph ARGS "${examples}/morph.xml"
  COUNTS "2:${panel}|1:${panel}[@data-channel='vertex morph']|1:${panel}[@data-channel='colour morph']")
add_test(NAME cli.plot_png
         COMMAND ${plot_dir}/png_size.sh $<TARGET_FILE:hsfanim> ${examples}/button.xml ${plot_out}/png
                 --events ${examples}/button.events)
set_tests_properties(cli.plot_png PROPERTIES SKIP_RETURN_CODE 77)
add_custom_target(update-plot-pictures
  COMMAND ${CMAKE_COMMAND} "-DHSFANIM=$<TARGET_FILE:hsfanim>" "-DARGS=${examples}/door.xml" -DOUT=${plot_out}/door.svg
          -DGOLDEN=${PROJECT_SOURCE_DIR}/docs/plot-door.svg -DUPDATE=1 -P ${plot_dir}/check_svg.cmake
  COMMAND ${CMAKE_COMMAND} "-DHSFANIM=$<TARGET_FILE:hsfanim>"
          "-DARGS=${examples}/button.xml|--events|${examples}/button.events" -DOUT=${plot_out}/button.svg
          -DGOLDEN=${plot_dir}/button.svg -DUPDATE=1 -P ${plot_dir}/check_svg.cmake
  DEPENDS hsfanim
  COMMENT "Rewriting docs/plot-door.svg and tests/plot/button.svg"
  VERBATIM)

hsfanim_cli_test(plot_help EXIT 0 MATCH "Usage: hsfanim plot.*--target T.*--events FILE.*Exit status: 0 written" ARGS plot --help)
hsfanim_cli_test(help_lists_plot EXIT 0 MATCH "migrate .*\n  plot  " ARGS --help)
hsfanim_cli_test(plot_no_input EXIT 2 MATCH "hsfanim plot: needs exactly one input file" ARGS plot -o x.svg)
hsfanim_cli_test(plot_no_output EXIT 2 MATCH "hsfanim plot: no output: give -o OUT.svg" ARGS plot data/ok.xml)
hsfanim_cli_test(plot_bad_range EXIT 2 MATCH "--to must be after --from" ARGS plot data/ok.xml --from 5 --to 5 -o x.svg)
hsfanim_cli_test(plot_bad_tick EXIT 2 MATCH "--from needs a tick" ARGS plot data/ok.xml --from x -o x.svg)
hsfanim_cli_test(plot_unknown_target EXIT 2
  MATCH "hsfanim plot: no target 'TOB:dor' in '.*door.xml'; did you mean 'TOB:door'\\?"
  ARGS plot ${examples}/door.xml --target TOB:dor -o ${plot_out}/never.svg)
hsfanim_cli_test(plot_unknown_animation EXIT 2 MATCH "no animation 'car/spun' in '.*wheels.xml'; did you mean 'car/spin'\\?"
  ARGS plot ${examples}/wheels.xml --animation car/spun -o ${plot_out}/never.svg)
hsfanim_cli_test(plot_output_is_input EXIT 2 MATCH "output 'data/ok.xml' is the input itself" ARGS plot data/ok.xml -o data/ok.xml)
hsfanim_cli_test(plot_invalid_xml EXIT 1 MATCH "TICK_NOT_INCREASING" ARGS plot data/bad_ticks.xml -o ${plot_out}/never.svg)
hsfanim_cli_test(plot_corrupt EXIT 1 MATCH "corrupt.hsfa: .*\\[malformed\\]" ARGS plot data/corrupt.hsfa -o ${plot_out}/never.svg)
hsfanim_cli_test(plot_missing EXIT 3 MATCH "hsfanim plot: cannot read 'missing.hsfa'" ARGS plot missing.hsfa -o ${plot_out}/never.svg)
hsfanim_cli_test(plot_bad_events EXIT 3 MATCH "hsfanim plot: 'data/ok.xml' is not a JSON list of events"
  ARGS plot ${examples}/button.xml --events data/ok.xml -o ${plot_out}/never.svg)
hsfanim_cli_test(plot_unwritable EXIT 3 MATCH "hsfanim plot: cannot write 'data/ok.xml/x.svg': Not a directory"
  ARGS plot data/ok.xml -o data/ok.xml/x.svg)
hsfanim_cli_test(plot_stdout EXIT 0 MATCH "^<\\?xml version=\"1.0\" encoding=\"UTF-8\"\\?>\n<svg .*</svg>\n$" ARGS plot data/ok.xml -o -)
hsfanim_cli_test(plot_never_written EXIT 3 MATCH "cannot read" ARGS dump ${plot_out}/never.svg)
set_tests_properties(cli.plot_never_written PROPERTIES DEPENDS
  "cli.plot_unknown_target;cli.plot_unknown_animation;cli.plot_invalid_xml;cli.plot_corrupt;cli.plot_missing;cli.plot_bad_events")
