# cmake -DGENERATE=hsfanim_generate -DHSFANIM=hsfanim -DWORK=dir -P generate_test.cmake
# Generates every shape small, at two seeds, and requires each result to lint
# with no diagnostic at all (-Werror, nothing printed), to compile and to play;
# the same seed must give the same bytes and the size must be near the request.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

include(${CMAKE_CURRENT_LIST_DIR}/run_checked.cmake)

function(lint_clean)
  run(${HSFANIM} lint --Werror --color=never ${ARGN})
  if(NOT out STREQUAL "")
    message(FATAL_ERROR "hsfanim lint ${ARGN} is not clean:\n${out}")
  endif()
endfunction()

foreach(seed 1 7)
  foreach(case "keyframes;60000" "keyframes;300000" "markup;40000")
    list(GET case 0 shape)
    list(GET case 1 size)
    set(xml ${WORK}/${shape}_${size}_${seed}.xml)
    run(${GENERATE} ${shape} --size ${size} --seed ${seed} -o ${xml})
    file(SIZE ${xml} bytes)
    math(EXPR low "${size} * 95 / 100")
    math(EXPR high "${size} * 105 / 100")
    if(bytes LESS low OR bytes GREATER high)
      message(FATAL_ERROR "${xml} has ${bytes} bytes; asked for ${size}")
    endif()
    lint_clean(${xml})
    run(${HSFANIM} compile --Werror ${xml} -o ${WORK}/${shape}_${size}_${seed}.hsfa)
    run(${HSFANIM} play --at 0,10,100,1000 ${WORK}/${shape}_${size}_${seed}.hsfa)
  endforeach()
  run(${GENERATE} tree ${WORK}/tree_${seed} --files 40 --seed ${seed})
  lint_clean(${WORK}/tree_${seed})
  run(${HSFANIM} compile --check --Werror ${WORK}/tree_${seed})
endforeach()

# Deterministic: the same request gives the same bytes, another seed others.
run(${GENERATE} keyframes --size 60000 --seed 1)
file(READ ${WORK}/keyframes_60000_1.xml first)
if(NOT out STREQUAL first)
  message(FATAL_ERROR "hsfanim_generate keyframes --seed 1 is not deterministic")
endif()
file(READ ${WORK}/keyframes_60000_7.xml other)
if(other STREQUAL first)
  message(FATAL_ERROR "--seed does not change the output")
endif()
