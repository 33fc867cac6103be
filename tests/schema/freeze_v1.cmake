# Freezes format v1 (schema/history/README.md), in one step:
#   schema/hsfanim.fbs       -> schema/history/hsfanim_v1.fbs (with a FROZEN header)
#   corpus/valid/<a>/<c>.xml -> corpus/binary/v1/<a>-<c>[-<variant>].hsfa, its
#                               .events and its .play golden
#                               (tests/runtime/play_goldens.cmake)
# for the cases listed below. Run through the freeze-schema-v1 target:
#   cmake --build --preset dev --target freeze-schema-v1
# or directly:
#   cmake -DHSFANIM=build/dev/compiler/hsfanim -P tests/schema/freeze_v1.cmake
# Frozen files are never overwritten: a run freezes only the listed files
# that corpus/binary/v1/ does not hold yet (how a minor version adds its
# binaries), and refuses when there are none. FORCE (-DFORCE=ON, or FORCE in
# the environment) freezes everything again, which is only right before v1 is
# released. Everything is made in WORK_DIR first and each exact binary's
# .play must equal the case's corpus/valid golden, so a failure leaves the
# frozen files as they were.
#
# -DMODE=check writes nothing: it fails unless corpus/binary/v1/ holds exactly
# the files listed (the schema.v1_frozen_set test).
cmake_minimum_required(VERSION 3.25)

# Chosen to cover the format with few files: together they hold every
# InterpolatorKind, nesting two levels deep, an instance of a nested source,
# sensors with conditions and actions, TCB keys, hold and relative flags,
# follow path, trail types, sub-targets, TargetObject rotation, scale and
# collision: most of the fields and enum values the whole corpus writes.
# These were frozen at minor 0.
#
# An entry "<a>/<c>:<variant>" freezes a binary of a later minor beside them,
# named <a>-<c>-<variant>.hsfa, which the compiler must write at that minor:
#   quantized  `compile --quantize`, minor 1 (quantized tracks). Its .play is
#              its own: quantized values differ from the exact golden.
#   packed     `compile`, minor 2 (decimal keys and packed ticks).
set(cases
  instancing/nested_source
  modifiers/step_interpolators
  morph/color_morph
  morph/vertex_morph
  nesting/deep
  position/follow_path
  position/tcb
  quaternion/relative_hold
  sensors/sensor_events
  targets/sub_targets
  targets/target_object
  trail/backward_full
  nesting/inherit_target:quantized
  quaternion/squad:quantized
  matrix/matrix:packed
  modifiers/step_interpolators:packed)

# case_parts(<entry> <case var> <name var> <variant var>)
function(case_parts entry case_var name_var variant_var)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 case)
  set(variant "")
  list(LENGTH parts n)
  if(n GREATER 1)
    list(GET parts 1 variant)
  endif()
  string(REPLACE "/" "-" name "${case}")
  if(variant)
    string(APPEND name "-${variant}")
  endif()
  set(${case_var} "${case}" PARENT_SCOPE)
  set(${name_var} "${name}" PARENT_SCOPE)
  set(${variant_var} "${variant}" PARENT_SCOPE)
endfunction()

get_filename_component(root "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
set(schema "${root}/schema/hsfanim.fbs")
set(frozen_schema "${root}/schema/history/hsfanim_v1.fbs")
set(frozen_dir "${root}/corpus/binary/v1")

# The frozen files the list gives, and their sources.
set(expected "")
foreach(entry IN LISTS cases)
  case_parts("${entry}" case name variant)
  list(APPEND expected "${name}.hsfa" "${name}.play")
  if(EXISTS "${root}/corpus/valid/${case}.events")
    list(APPEND expected "${name}.events")
  endif()
endforeach()
list(SORT expected)

if(MODE STREQUAL "check")
  file(GLOB present RELATIVE "${frozen_dir}" "${frozen_dir}/*")
  list(SORT present)
  if(NOT present STREQUAL expected)
    set(missing ${expected})
    set(extra ${present})
    if(present)
      list(REMOVE_ITEM missing ${present})
    endif()
    if(expected)
      list(REMOVE_ITEM extra ${expected})
    endif()
    message(FATAL_ERROR "corpus/binary/v1/ is not what tests/schema/freeze_v1.cmake lists:\n"
                        "  missing: ${missing}\n  not listed: ${extra}\n"
                        "Frozen binaries are never edited or removed by hand (schema/history/README.md).")
  endif()
  list(LENGTH cases n)
  message(STATUS "corpus/binary/v1: the ${n} listed cases")
  return()
endif()

if(NOT HSFANIM)
  message(FATAL_ERROR "freeze_v1.cmake: -DHSFANIM=<path of the hsfanim program> is needed")
endif()
if(NOT DEFINED FORCE AND DEFINED ENV{FORCE})
  set(FORCE "$ENV{FORCE}")
endif()
get_filename_component(HSFANIM "${HSFANIM}" ABSOLUTE)
if(NOT DEFINED WORK_DIR)
  set(WORK_DIR "${root}/build/freeze-v1")
endif()

# What this run freezes: every listed file, with FORCE; otherwise the entries
# whose binary is not frozen yet.
set(todo "")
foreach(entry IN LISTS cases)
  case_parts("${entry}" case name variant)
  if(FORCE OR NOT EXISTS "${frozen_dir}/${name}.hsfa")
    list(APPEND todo "${entry}")
  endif()
  if(NOT EXISTS "${root}/corpus/valid/${case}.xml")
    message(FATAL_ERROR "corpus/valid/${case}.xml does not exist (the list in ${CMAKE_CURRENT_LIST_FILE})")
  endif()
endforeach()
if(NOT todo)
  message(FATAL_ERROR "Every listed v1 binary is frozen already, and frozen files are never overwritten. "
                      "Add an entry to the list in ${CMAKE_CURRENT_LIST_FILE} to freeze more; before v1's "
                      "release, FORCE=ON cmake --build --preset dev --target freeze-schema-v1 (or -DFORCE=ON) "
                      "freezes everything again.")
endif()

# Stage everything.
set(stage "${WORK_DIR}/v1")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${stage}")
if(FORCE OR NOT EXISTS "${frozen_schema}")
  file(READ "${schema}" text)
  file(WRITE "${WORK_DIR}/hsfanim_v1.fbs"
    "// FROZEN: format major 1, as released. Never edit this file.\n"
    "//\n"
    "// A copy of schema/hsfanim.fbs made by the freeze-schema-v1 target\n"
    "// (tests/schema/freeze_v1.cmake). schema/hsfanim.fbs must stay able to read\n"
    "// every v1 buffer: tests/schema checks it against this file with\n"
    "// `flatc --conform` and schema_evolution, and plays the v1 binaries of\n"
    "// corpus/binary/v1/. The rules and how to release v2: schema/history/README.md.\n"
    "\n"
    "${text}")
endif()
foreach(entry IN LISTS todo)
  case_parts("${entry}" case name variant)
  set(options "")
  set(minor "")
  if(variant STREQUAL "quantized")
    set(options --quantize)
    set(minor 1)
  elseif(variant STREQUAL "packed")
    set(minor 2)
  elseif(variant)
    message(FATAL_ERROR "${entry}: unknown variant '${variant}' (quantized, packed)")
  endif()
  execute_process(COMMAND ${HSFANIM} compile ${options} "${root}/corpus/valid/${case}.xml" -o "${stage}/${name}.hsfa"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${stage}/${name}.hsfa")
    message(FATAL_ERROR "hsfanim compile ${options} ${case}.xml exited ${rc}:\n${out}${err}")
  endif()
  if(minor)
    execute_process(COMMAND ${HSFANIM} dump "${stage}/${name}.hsfa" RESULT_VARIABLE rc OUTPUT_VARIABLE dumped)
    if(NOT rc EQUAL 0 OR NOT dumped MATCHES "\"format_version\": {\"major\": 1, \"minor\": ${minor}}")
      message(FATAL_ERROR "${name}.hsfa is meant to show format 1.${minor}, but the compiler wrote another minor "
                          "(hsfanim dump exited ${rc}): choose another case for it")
    endif()
  endif()
  if(EXISTS "${root}/corpus/valid/${case}.events")
    file(COPY_FILE "${root}/corpus/valid/${case}.events" "${stage}/${name}.events")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -DHSFANIM=${HSFANIM} -DCORPUS=${stage} -DEXT=hsfa -DUPDATE=1
                        -P "${root}/tests/runtime/play_goldens.cmake"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "playing the staged v1 binaries failed")
endif()
foreach(entry IN LISTS todo)
  case_parts("${entry}" case name variant)
  if(variant STREQUAL "quantized")
    continue()
  endif()
  file(READ "${stage}/${name}.play" got)
  file(READ "${root}/corpus/valid/${case}.play" want)
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "${name}.hsfa plays otherwise than corpus/valid/${case}.play says: bring the "
                        "corpus goldens up to date (update-play-goldens) before freezing")
  endif()
endforeach()

# Add the staged files (with FORCE, replace every frozen file).
if(FORCE)
  file(REMOVE_RECURSE "${frozen_dir}")
endif()
file(MAKE_DIRECTORY "${frozen_dir}")
file(GLOB staged "${stage}/*")
file(COPY ${staged} DESTINATION "${frozen_dir}")
if(EXISTS "${WORK_DIR}/hsfanim_v1.fbs")
  file(COPY_FILE "${WORK_DIR}/hsfanim_v1.fbs" "${frozen_schema}")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
list(LENGTH todo n)
message(STATUS "Froze ${n} binaries in corpus/binary/v1/")
