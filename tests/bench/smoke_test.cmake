# cmake -DBENCH=hsfanim_bench -DGENERATE=hsfanim_generate -DRIG=hsfanim_rig -DHSFANIM=hsfanim -DWORK=dir
#       -P smoke_test.cmake
# Runs every benchmark of hsfanim_bench once (--benchmark_min_time=0) on tiny
# inputs, so that the benchmarks keep building and running; nothing is timed.
# Every benchmark must run without error, and each group must be there.
cmake_policy(SET CMP0057 NEW)  # if(IN_LIST)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

include(${CMAKE_CURRENT_LIST_DIR}/run_checked.cmake)

run(${GENERATE} keyframes --size 30k -o ${WORK}/keyframes.xml)
run(${GENERATE} markup --size 20k -o ${WORK}/markup.xml)
run(${HSFANIM} compile ${WORK}/keyframes.xml -o ${WORK}/keyframes.hsfa)
run(${RIG} --animations 10 --keys 5 -o ${WORK}/rig.xml)
run(${HSFANIM} compile ${WORK}/rig.xml -o ${WORK}/rig.hsfa)
run(${RIG} --animations 10 --ends -o ${WORK}/ends.xml)
run(${HSFANIM} compile ${WORK}/ends.xml -o ${WORK}/ends.hsfa)
run(${BENCH} --benchmark_min_time=0 --benchmark_format=json --benchmark_out=${WORK}/bench.json
             --xml=keyframes=${WORK}/keyframes.xml --xml=markup=${WORK}/markup.xml
             --hsfa=${WORK}/keyframes.hsfa --rig=${WORK}/rig.hsfa --rig-limit=${WORK}/rig.hsfa
             --rig-ends=${WORK}/ends.hsfa)
file(READ ${WORK}/bench.json json)
string(JSON count LENGTH "${json}" benchmarks)
set(names "")
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${json}" benchmarks ${i} name)
  string(JSON error ERROR_VARIABLE no_error GET "${json}" benchmarks ${i} error_occurred)
  if(error)
    message(FATAL_ERROR "benchmark ${name} failed:\n${json}")
  endif()
  string(REGEX REPLACE "/real_time$" "" name "${name}")
  list(APPEND names ${name})
endforeach()
foreach(expected lint/keyframes compile/keyframes lint_peer_xmlreader/keyframes lint/markup compile/markup
                 lint_peer_xmlreader/markup schema_compile open open_stage_crc open_stage_verifier open_peer_memcpy
                 play_forward play_seek play_peer_stream_keys play_frame_at_limit play_events_at_limit)
  if(NOT "${expected}" IN_LIST names)
    message(FATAL_ERROR "hsfanim_bench ran no benchmark ${expected}; it ran: ${names}")
  endif()
endforeach()
