# The consumption test: installs this build into a fresh prefix, then
# configures, builds and runs tests/package/consumer against it, and checks
# that hsfanim_add_animations rebuilds exactly what changed.
#   cmake -DBUILD=<this build> -DSOURCE=<consumer dir> -DWORK=<dir> -DCXX=<compiler>
#         [-DCXX_FLAGS=...] -P consume.cmake
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
foreach(f bin/hsfanim lib/libhsfanim_rt.a include/hsfanim/rt/player.h include/hsfanim/fb/hsfanim_generated.h
          share/hsfanim/hsfanim.xsd share/hsfanim/hsfanim.fbs share/man/man1/hsfanim-lint.1
          share/bash-completion/completions/hsfanim lib/pkgconfig/hsfanim-runtime.pc
          lib/cmake/hsfanim/hsfanimConfig.cmake)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

# The manual reads from the prefix as `man` finds it there (MANPATH), with
# the DIAGNOSTICS section generated from the catalogue.
find_program(MAN man)
if(MAN)
  run(${CMAKE_COMMAND} -E env MANPATH=${prefix}/share/man MANWIDTH=80 ${MAN} -P cat hsfanim-lint)
  if(NOT out MATCHES "hsfanim-lint +- " OR NOT out MATCHES "DIAGNOSTICS" OR NOT out MATCHES "TICK_NOT_INCREASING")
    message(FATAL_ERROR "man hsfanim-lint does not show the installed page:\n${out}")
  endif()
  run(${CMAKE_COMMAND} -E env MANPATH=${prefix}/share/man ${MAN} -P cat 5 hsfanim-format)
  if(NOT out MATCHES "hsfanim-format +- ")
    message(FATAL_ERROR "man 5 hsfanim-format does not show the installed page:\n${out}")
  endif()
else()
  message(WARNING "man is not installed: the installed pages were not read")
endif()

# The consumer's sources are copied, so that the test can edit its XML.
file(COPY ${SOURCE}/ DESTINATION ${WORK}/src)
set(build ${WORK}/build)
run(${CMAKE_COMMAND} -S ${WORK}/src -B ${build} -G Ninja -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_CXX_COMPILER=${CXX} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CXX_FLAGS}")
run(${CMAKE_COMMAND} --build ${build})
if(NOT out MATCHES "Compiling animation door.xml")
  message(FATAL_ERROR "the animation was not compiled:\n${out}")
endif()
run(${build}/consumer)
if(NOT out STREQUAL "tick 0 x 0\ntick 5 x 1\ntick 10 x 2\n")
  message(FATAL_ERROR "unexpected output of the consumer:\n${out}")
endif()

# Untouched: nothing to do. Edited: compiled again, and the program sees it.
run(${CMAKE_COMMAND} --build ${build})
if(out MATCHES "Compiling animation")
  message(FATAL_ERROR "an untouched animation was compiled again:\n${out}")
endif()
file(READ ${WORK}/src/door.xml xml)
string(REPLACE "[2 0 0]" "[4 0 0]" xml "${xml}")
file(WRITE ${WORK}/src/door.xml "${xml}")
run(${CMAKE_COMMAND} --build ${build})
if(NOT out MATCHES "Compiling animation door.xml")
  message(FATAL_ERROR "an edited animation was not compiled again:\n${out}")
endif()
run(${build}/consumer)
if(NOT out STREQUAL "tick 0 x 0\ntick 5 x 2\ntick 10 x 4\n")
  message(FATAL_ERROR "the consumer does not see the edited animation:\n${out}")
endif()

# An animation with errors fails the build, with lint's diagnostic.
string(REPLACE "0 10" "0 10 5" bad "${xml}")
file(WRITE ${WORK}/src/door.xml "${bad}")
execute_process(COMMAND ${CMAKE_COMMAND} --build ${build} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT "${out}${err}" MATCHES "door.xml:[0-9]+:[0-9]+: error: [^\n]*TICK_NOT_INCREASING")
  message(FATAL_ERROR "a broken animation did not fail the build (${rc}):\n${out}${err}")
endif()
