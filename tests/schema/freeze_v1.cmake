# Freezes format v1 (schema/history/README.md), in one step:
#   schema/hsfanim.fbs       -> schema/history/hsfanim_v1.fbs (with a FROZEN header)
#   corpus/valid/<a>/<c>.xml -> corpus/binary/v1/<a>-<c>.hsfa, its .events and
#                               its .play golden (tests/runtime/play_goldens.cmake)
# for the cases listed below. Run through the freeze-schema-v1 target:
#   FORCE=ON cmake --build --preset dev --target freeze-schema-v1
# or directly:
#   cmake -DHSFANIM=build/dev/compiler/hsfanim -DFORCE=ON -P tests/schema/freeze_v1.cmake
# It refuses to overwrite a frozen file without FORCE (-DFORCE=ON, or FORCE in
# the environment). Everything is made in WORK_DIR first and each .play must
# equal the case's corpus/valid golden, so a failure leaves the frozen files
# as they were.
#
# -DMODE=check writes nothing: it fails unless corpus/binary/v1/ holds exactly
# the files listed (the schema.v1_frozen_set test).
cmake_minimum_required(VERSION 3.25)

# Chosen to cover the format with few files: together they hold every
# InterpolatorKind, nesting two levels deep, an instance of a nested source,
# sensors with conditions and actions, TCB keys, hold and relative flags,
# follow path, trail types, sub-targets, TargetObject rotation, scale and
# collision: most of the fields and enum values the whole corpus writes.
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
  trail/backward_full)

get_filename_component(root "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
set(schema "${root}/schema/hsfanim.fbs")
set(frozen_schema "${root}/schema/history/hsfanim_v1.fbs")
set(frozen_dir "${root}/corpus/binary/v1")

# The frozen files the list gives, and their sources.
set(expected "")
foreach(case IN LISTS cases)
  string(REPLACE "/" "-" name "${case}")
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

file(GLOB already "${frozen_dir}/*")
if(EXISTS "${frozen_schema}")
  list(APPEND already "${frozen_schema}")
endif()
if(already AND NOT FORCE)
  list(JOIN already "\n  " shown)
  message(FATAL_ERROR "v1 is frozen already:\n  ${shown}\n"
                      "A released format is never frozen again. Before its release, re-freeze with "
                      "FORCE=ON cmake --build --preset dev --target freeze-schema-v1 (or -DFORCE=ON).")
endif()

foreach(case IN LISTS cases)
  if(NOT EXISTS "${root}/corpus/valid/${case}.xml")
    message(FATAL_ERROR "corpus/valid/${case}.xml does not exist (the list in ${CMAKE_CURRENT_LIST_FILE})")
  endif()
endforeach()

# Stage everything.
set(stage "${WORK_DIR}/v1")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${stage}")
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
foreach(case IN LISTS cases)
  string(REPLACE "/" "-" name "${case}")
  execute_process(COMMAND ${HSFANIM} compile "${root}/corpus/valid/${case}.xml" -o "${stage}/${name}.hsfa"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${stage}/${name}.hsfa")
    message(FATAL_ERROR "hsfanim compile ${case}.xml exited ${rc}:\n${out}${err}")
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
foreach(case IN LISTS cases)
  string(REPLACE "/" "-" name "${case}")
  file(READ "${stage}/${name}.play" got)
  file(READ "${root}/corpus/valid/${case}.play" want)
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "${name}.hsfa plays otherwise than corpus/valid/${case}.play says: bring the "
                        "corpus goldens up to date (update-play-goldens) before freezing")
  endif()
endforeach()

# Replace the frozen files.
file(REMOVE_RECURSE "${frozen_dir}")
file(MAKE_DIRECTORY "${frozen_dir}")
file(GLOB staged "${stage}/*")
file(COPY ${staged} DESTINATION "${frozen_dir}")
file(COPY_FILE "${WORK_DIR}/hsfanim_v1.fbs" "${frozen_schema}")
file(REMOVE_RECURSE "${WORK_DIR}")
list(LENGTH cases n)
message(STATUS "Froze schema/history/hsfanim_v1.fbs and ${n} binaries in corpus/binary/v1/")
