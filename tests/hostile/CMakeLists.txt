# Hostile XML through `hsfanim lint` (reliability.md §7 A): one driver,
# hostile_lint.cpp, one ctest test per group of cases. Inputs are generated
# at test time under the build tree; nothing big is committed.
find_package(ZLIB REQUIRED)
find_program(STRACE strace)

add_executable(hostile_lint hostile_lint.cpp)
target_link_libraries(hostile_lint PRIVATE ZLIB::ZLIB Threads::Threads)
hsfanim_warnings(hostile_lint)

set(hostile_flags "")
if(HSFANIM_SANITIZE)
  list(APPEND hostile_flags --sanitized)  # scaled time and RSS bars
endif()
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  list(APPEND hostile_flags --unoptimized)  # the bars are for optimised builds
endif()
if(STRACE)
  list(APPEND hostile_flags --strace ${STRACE})
endif()

foreach(group xxe entities gzip depth size_cap many_errors big_lines numbers locale hygiene exit_codes strace)
  add_test(NAME hostile.${group}
           COMMAND hostile_lint $<TARGET_FILE:hsfanim> ${CMAKE_CURRENT_BINARY_DIR}/work ${group} ${hostile_flags})
  set_tests_properties(hostile.${group} PROPERTIES LABELS hostile SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()

# Many errors, capped and counted (reliability.md §7 A.6), without a timed assertion.
add_test(NAME hostile.many_errors_cap COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/many_errors.sh $<TARGET_FILE:hsfanim> ${CMAKE_CURRENT_BINARY_DIR}/work/many_errors_cap)
set_tests_properties(hostile.many_errors_cap PROPERTIES LABELS hostile TIMEOUT 300)

# Label `large`: the tests that lint files of many MB (the size cap at 16 MiB,
# 200 000 errors) for time and memory bars set for builds without
# sanitizers. CI's asan workflow leaves them to the dev one (CMakePresets.json),
# where they cost half as much (43 s against 88 s, one at a time); its unit
# tests still read an 11 MB input under ASan and UBSan ("reader: inputs above
# libxml2's 10 MB look-ahead limit").
set_tests_properties(hostile.size_cap hostile.many_errors hostile.many_errors_cap PROPERTIES LABELS "hostile;large")

# Product bugs these tests found (the cases marked KNOWN_BUG in hostile_lint.cpp), as expected
# failures: the test passes while each still reproduces and fails once one is fixed, so that the
# fixed case is moved to its group.
add_test(NAME hostile.regressions
         COMMAND hostile_lint $<TARGET_FILE:hsfanim> ${CMAKE_CURRENT_BINARY_DIR}/work regressions ${hostile_flags})
set_tests_properties(hostile.regressions PROPERTIES LABELS "hostile" TIMEOUT 60)

# Atomic output of compile under injected failures and kills (strace).
# Not in sanitizer builds: LeakSanitizer cannot run under ptrace, and the
# injected write errors hit the sanitizers' own reports; the system calls
# of the write are the same in the plain build, which runs it.
if(STRACE AND NOT HSFANIM_SANITIZE)
  add_test(NAME hostile.atomic_output
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/atomic_output.sh $<TARGET_FILE:hsfanim> ${STRACE}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/atomic_output
                   ${PROJECT_SOURCE_DIR}/corpus/valid/axis_rotation/default_axis.xml)
  set_tests_properties(hostile.atomic_output PROPERTIES LABELS hostile SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# Out of memory fails closed (reliability.md §7 A.12): lint and compile in
# process, through the tool's own subcommands, with the N-th allocation of
# operator new or libxml2 failing, for every N, once and from N on. Its own executable: it
# replaces the global operator new. Small files only: each needs a few
# hundred runs per command (oom_sweep.cpp has the counts).
add_executable(hostile_oom oom_sweep.cpp failing_allocator.cpp
               ${PROJECT_SOURCE_DIR}/compiler/tool/lint.cpp
               ${PROJECT_SOURCE_DIR}/compiler/tool/compile.cpp
               ${PROJECT_SOURCE_DIR}/compiler/tool/front_end.cpp
               ${PROJECT_SOURCE_DIR}/compiler/tool/report.cpp
               ${PROJECT_SOURCE_DIR}/compiler/tool/options.cpp
               ${PROJECT_SOURCE_DIR}/compiler/tool/inputs.cpp
               ${PROJECT_SOURCE_DIR}/compiler/tool/atomic_file.cpp
               ${PROJECT_SOURCE_DIR}/compiler/tool/read_bytes.cpp)
target_include_directories(hostile_oom PRIVATE ${PROJECT_SOURCE_DIR}/compiler/tool
                                               ${PROJECT_BINARY_DIR}/compiler/include)
target_link_libraries(hostile_oom PRIVATE hsfanim::check hsfanim::lower PkgConfig::LIBXML2 fmt::fmt)
hsfanim_warnings(hostile_oom)
set(oom_corpus ${PROJECT_SOURCE_DIR}/corpus)
add_test(NAME hostile.oom
         COMMAND hostile_oom ${CMAKE_CURRENT_BINARY_DIR}/work/oom
                 ${oom_corpus}/valid/position/linear.xml
                 ${oom_corpus}/valid/position/tcb.xml
                 ${oom_corpus}/valid/sensors/click.xml
                 ${oom_corpus}/invalid/SCHEMA_INVALID/attribute_type.xml)
set_tests_properties(hostile.oom PROPERTIES LABELS hostile TIMEOUT 600)

# Deterministic output (reliability.md §7 B.9): the same bytes from another
# directory, locale, time zone and umask, exact and quantized.
add_test(NAME hostile.deterministic
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deterministic.sh $<TARGET_FILE:hsfanim>
                 ${CMAKE_CURRENT_BINARY_DIR}/work/deterministic
                 ${PROJECT_SOURCE_DIR}/corpus/valid/nesting/deep.xml
                 ${PROJECT_SOURCE_DIR}/corpus/valid/sensors/click.xml
                 ${PROJECT_SOURCE_DIR}/corpus/valid/quaternion/squad.xml)
set_tests_properties(hostile.deterministic PROPERTIES LABELS hostile TIMEOUT 60)

# The XSD's shape (reliability.md §7 E.2): no identity constraints, no bounded
# maxOccurs above 1, nothing included.
find_program(XMLLINT xmllint REQUIRED)
add_test(NAME hostile.xsd_shape COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/xsd_shape.sh ${XMLLINT}
                                        ${PROJECT_SOURCE_DIR}/schema/hsfanim.xsd)
set_tests_properties(hostile.xsd_shape PROPERTIES LABELS hostile TIMEOUT 30)

# load_acceptance_test.cpp (a unit test: the glob puts it into hsfanim_unit_tests)
# wraps libxml2's external-entity loader to count requests.
target_link_libraries(hsfanim_unit_tests PRIVATE PkgConfig::LIBXML2)
