# Fuzz targets (reliability.md §7 C, practices.md item 10).
#
# Each target is one file, tests/fuzz/<name>.cpp, defining LLVMFuzzerTestOneInput.
# With HSFANIM_FUZZ_WITH_LIBFUZZER=ON (clang; the `fuzz` preset) it links
# libFuzzer; with HSFANIM_FUZZ_WITH_AFL=ON (afl-clang-fast++; the `afl`
# preset) AFL++'s driver; otherwise it links replay_main.cpp and is an
# ordinary program. Either way a ctest test `fuzz.<name>` replays the seeds
# and past crashers.
#
# Adding a target is one line:
#   hsfanim_fuzz_target(fuzz_compile LIBS hsfanim::lower SEEDS ${xml_seeds})

set(HSFANIM_FUZZ_DICT ${CMAKE_CURRENT_SOURCE_DIR}/hsfanim.dict)
# Past crashers: corpus/regress/<target>/, one named file each (its README).
set(HSFANIM_FUZZ_REGRESS ${PROJECT_SOURCE_DIR}/corpus/regress)
# libFuzzer's engine flag; AFL++ takes the same one through afl-clang-fast++.
set(HSFANIM_FUZZ_ENGINE_FLAGS "-fsanitize=fuzzer" CACHE STRING "Link flags of the fuzzing engine")
# Builds every target: `cmake --build --preset fuzz` builds only this.
add_custom_target(fuzz-targets)

# hsfanim_fuzz_target(NAME [LIBS lib...] [SEEDS dir-or-file...] [SUFFIX .ext])
# SEEDS are replayed (from directories, only files ending in SUFFIX, default
# .xml); corpus/regress/<NAME>/ always is.
function(hsfanim_fuzz_target name)
  cmake_parse_arguments(F "" "SUFFIX" "LIBS;SEEDS" ${ARGN})
  if(NOT F_SUFFIX)
    set(F_SUFFIX .xml)
  endif()
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  hsfanim_warnings(${name})
  if(HSFANIM_FUZZ_WITH_LIBFUZZER OR HSFANIM_FUZZ_WITH_AFL)
    separate_arguments(engine UNIX_COMMAND "${HSFANIM_FUZZ_ENGINE_FLAGS}")
    target_compile_options(${name} PRIVATE ${engine})
    target_link_options(${name} PRIVATE ${engine})
  endif()
  if(HSFANIM_FUZZ_WITH_LIBFUZZER)
    # -runs=0: execute every input of the given directories once, mutate nothing.
    set(replay -runs=0 ${F_SEEDS})
    if(EXISTS ${HSFANIM_FUZZ_REGRESS}/${name})
      list(APPEND replay ${HSFANIM_FUZZ_REGRESS}/${name})
    endif()
  elseif(HSFANIM_FUZZ_WITH_AFL)
    # AFL++'s driver runs the files it is given, one by one (no directories):
    # the list as of configure time.
    set(replay "")
    foreach(seed IN LISTS F_SEEDS)
      if(IS_DIRECTORY ${seed})
        file(GLOB_RECURSE found ${seed}/*${F_SUFFIX})
        list(SORT found)
        list(APPEND replay ${found})
      else()
        list(APPEND replay ${seed})
      endif()
    endforeach()
    file(GLOB_RECURSE found ${HSFANIM_FUZZ_REGRESS}/${name}/*)
    list(SORT found)
    list(APPEND replay ${found})
  else()
    target_sources(${name} PRIVATE replay_main.cpp)
    set(replay --suffix=${F_SUFFIX} ${F_SEEDS})
    if(EXISTS ${HSFANIM_FUZZ_REGRESS}/${name})
      list(APPEND replay --suffix= ${HSFANIM_FUZZ_REGRESS}/${name})
    endif()
  endif()
  add_test(NAME fuzz.${name} COMMAND ${name} ${replay})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  add_dependencies(fuzz-targets ${name})
  set_property(GLOBAL APPEND PROPERTY HSFANIM_FUZZ_TARGETS ${name})
endfunction()

# hsfanim_fuzz_untraced(lib...): for each static library, a copy
# <lib>_untraced of the same sources, include directories, definitions and
# options, built without -fsanitize-coverage=trace-cmp and linking the copies
# of the others it names (edge coverage stays: libFuzzer's `cov` and features
# are the same). Comparison tracing feeds libFuzzer's table of compared
# values, whose words it writes into inputs: for fuzz_roundtrip the bytes are
# choices, not the document the libraries compare, so those words stand for
# nothing there, while the tracing calls (every compare of the library code)
# took a quarter of its time (tests/fuzz/README.md, "Speed"). Every other
# target's bytes are what the libraries compare, and they keep it.
function(hsfanim_fuzz_untraced)
  foreach(lib IN LISTS ARGN)
    get_target_property(dir ${lib} SOURCE_DIR)
    get_target_property(sources ${lib} SOURCES)
    list(TRANSFORM sources PREPEND ${dir}/ REGEX "^[^/$]")
    add_library(${lib}_untraced STATIC EXCLUDE_FROM_ALL ${sources})
    foreach(property INCLUDE_DIRECTORIES INTERFACE_INCLUDE_DIRECTORIES COMPILE_DEFINITIONS
                     INTERFACE_COMPILE_DEFINITIONS COMPILE_OPTIONS LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
      get_target_property(value ${lib} ${property})
      if(NOT value)
        continue()
      endif()
      foreach(other IN LISTS ARGN)  # hsfanim::x or hsfanim_x -> hsfanim_x_untraced
        string(REGEX REPLACE "^hsfanim_" "" short ${other})
        string(REGEX REPLACE "(hsfanim::${short}|${other})(;|>|$)" "${other}_untraced\\2" value "${value}")
      endforeach()
      set_property(TARGET ${lib}_untraced PROPERTY ${property} "${value}")
    endforeach()
    target_compile_options(${lib}_untraced PRIVATE -fno-sanitize-coverage=trace-cmp)
  endforeach()
endfunction()

set(xml_seeds ${PROJECT_SOURCE_DIR}/corpus/valid ${PROJECT_SOURCE_DIR}/corpus/invalid)

hsfanim_fuzz_target(fuzz_lint LIBS hsfanim::check SEEDS ${xml_seeds})
hsfanim_fuzz_target(fuzz_item_parser LIBS hsfanim::model SEEDS ${xml_seeds})
hsfanim_fuzz_target(fuzz_compile LIBS hsfanim::lower hsfanim::rt SEEDS ${xml_seeds})
# The frozen binaries are its seeds; corpus/regress/fuzz_runtime/ holds past crashers.
hsfanim_fuzz_target(fuzz_runtime LIBS hsfanim::rt SEEDS ${PROJECT_SOURCE_DIR}/corpus/binary SUFFIX .hsfa)
hsfanim_fuzz_target(fuzz_migrate LIBS hsfanim::hoops hsfanim::model SEEDS ${PROJECT_SOURCE_DIR}/corpus/hoops SUFFIX .hoops)
# Structure-aware: its inputs are choices, not XML; corpus/regress/fuzz_roundtrip/ holds its seeds.
# With libFuzzer it is built, and links copies of the libraries built,
# without comparison tracing (hsfanim_fuzz_untraced above): its generator's
# choices are bytes modulo a count, which no compared value stands for.
if(HSFANIM_FUZZ_WITH_LIBFUZZER)
  hsfanim_fuzz_untraced(hsfanim_diag hsfanim_model hsfanim_check hsfanim_rt hsfanim_lower)
  hsfanim_fuzz_target(fuzz_roundtrip LIBS hsfanim_lower_untraced hsfanim_rt_untraced)
  target_compile_options(fuzz_roundtrip PRIVATE -fno-sanitize-coverage=trace-cmp)
else()
  hsfanim_fuzz_target(fuzz_roundtrip LIBS hsfanim::lower hsfanim::rt)
endif()

# The list of targets, for .ci/fuzz-smoke: one name per line.
get_property(targets GLOBAL PROPERTY HSFANIM_FUZZ_TARGETS)
list(JOIN targets "\n" targets_text)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/targets.txt "${targets_text}\n")

# The product binaries carry no fuzz mode (reliability.md §7 C.8): in every
# build that is not itself a fuzz build (dev, asan, release), `hsfanim` and the
# runtime library have no fuzzing symbols and check the checksum.
if(NOT HSFANIM_FUZZ_WITH_LIBFUZZER AND NOT HSFANIM_FUZZ_WITH_AFL)
  find_program(NM NAMES ${CMAKE_NM} nm)
  add_test(NAME fuzz.no_fuzz_mode
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_fuzz_mode.sh ${NM} $<TARGET_FILE:hsfanim>
                   ${PROJECT_SOURCE_DIR}/corpus/valid/position/linear.xml ${CMAKE_CURRENT_BINARY_DIR}/no_fuzz_mode
                   $<TARGET_FILE:hsfanim_rt>)
  set_tests_properties(fuzz.no_fuzz_mode PROPERTIES LABELS fuzz TIMEOUT 60)
endif()

# Random corruption behind the checksum (reliability.md §7 B.3): resealed
# 1-8-byte overwrites of every frozen binary (corruption_sweep.cpp). The bar,
# 200 000 per file, in optimised builds; Debug and sanitizer builds (CI's dev
# and asan) sweep fewer, as each mutant costs 10-50 times more there. Not in
# the fuzz builds: the asan workflow already sweeps under ASan and UBSan, and
# fuzz_runtime mutates the same binaries there.
if(NOT HSFANIM_FUZZ_WITH_LIBFUZZER AND NOT HSFANIM_FUZZ_WITH_AFL)
  add_executable(corruption_sweep corruption_sweep.cpp)
  target_include_directories(corruption_sweep PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(corruption_sweep PRIVATE hsfanim::rt)
  hsfanim_warnings(corruption_sweep)
  file(GLOB frozen_binaries ${PROJECT_SOURCE_DIR}/corpus/binary/v1/*.hsfa)
  list(SORT frozen_binaries)
  set(mutants 200000)
  if(HSFANIM_SANITIZE)
    set(mutants 4000)
  elseif(CMAKE_BUILD_TYPE STREQUAL "Debug")
    set(mutants 20000)
  endif()
  set(HSFANIM_CORRUPTION_MUTANTS ${mutants} CACHE STRING "Mutants per file of the fuzz.corruption test")
  add_test(NAME fuzz.corruption COMMAND corruption_sweep ${HSFANIM_CORRUPTION_MUTANTS} ${frozen_binaries})
  set_tests_properties(fuzz.corruption PROPERTIES LABELS fuzz TIMEOUT 900)
endif()
