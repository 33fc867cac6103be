# The play goldens: for every corpus/valid/<area>/<case>.xml,
#   hsfanim play <case>.xml --at TICKS [--events <case>.events]
# must print exactly <case>.play. A missing golden fails, and so does a
# CORPUS without any case; -DUPDATE=1 (the update-play-goldens target)
# rewrites them. TICKS are fixed for the whole corpus: the start, early and
# middle ticks, and ticks past every case's end (the corpus's timelines end by
# tick 60), so each golden shows the start, the motion, the end and the rest
# after it. <case>.events (optional, JSON, see `hsfanim play --help`) posts
# pointer events, for the sensor cases.
#
# -DEXT=hsfa plays every <case>.hsfa of CORPUS instead, the same way (the
# frozen binaries of corpus/binary/v<MAJOR>/, tests/schema/CMakeLists.txt);
# -DUPDATE_TARGET names what rewrites those goldens, for the message.
cmake_minimum_required(VERSION 3.25)
set(ticks "0,1,2,5,8,10,12,15,20,25,30,40,45,60,75,100")
if(NOT DEFINED EXT)
  set(EXT xml)
endif()
if(NOT DEFINED UPDATE_TARGET)
  set(UPDATE_TARGET update-play-goldens)
endif()
file(GLOB_RECURSE cases LIST_DIRECTORIES false "${CORPUS}/*.${EXT}")
list(SORT cases)
set(failed "")
set(count 0)
foreach(xml IN LISTS cases)
  get_filename_component(dir "${xml}" DIRECTORY)
  get_filename_component(stem "${xml}" NAME_WE)
  set(golden "${dir}/${stem}.play")
  set(args play "${stem}.${EXT}" --at ${ticks})
  if(EXISTS "${dir}/${stem}.events")
    list(APPEND args --events "${stem}.events")
  endif()
  execute_process(COMMAND ${HSFANIM} ${args} WORKING_DIRECTORY "${dir}"
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  file(RELATIVE_PATH rel "${CORPUS}" "${xml}")
  math(EXPR count "${count} + 1")
  if(NOT rc EQUAL 0)
    list(APPEND failed "${rel}: hsfanim play exited ${rc}: ${err}")
    continue()
  endif()
  if(UPDATE)
    file(WRITE "${golden}" "${out}")
    continue()
  endif()
  if(NOT EXISTS "${golden}")
    list(APPEND failed "${rel}: no golden ${stem}.play (run the ${UPDATE_TARGET} target)")
    continue()
  endif()
  file(READ "${golden}" want)
  if(NOT want STREQUAL out)
    file(WRITE "${dir}/${stem}.play.actual" "${out}")
    list(APPEND failed "${rel}: differs from ${stem}.play (see ${stem}.play.actual)")
  else()
    file(REMOVE "${dir}/${stem}.play.actual")
  endif()
endforeach()
if(count EQUAL 0)
  list(APPEND failed "no *.${EXT} case in ${CORPUS}")
endif()
if(failed)
  list(JOIN failed "\n  " shown)
  message(FATAL_ERROR "play goldens:\n  ${shown}")
endif()
message(STATUS "play goldens: ${count} cases")
