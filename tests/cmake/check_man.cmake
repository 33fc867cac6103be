# cmake -DPAGE=page.1 -DHSFANIM=prog [-DCOMMAND=lint] -DGROFF=groff -P check_man.cmake
# Fails when groff warns about the page, or when an option that
# `hsfanim [COMMAND] --help` lists is missing from the page.
execute_process(COMMAND ${GROFF} -man -ww -z ${PAGE} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT "${out}${err}" STREQUAL "")
  message(FATAL_ERROR "groff -man -ww -z ${PAGE}:\n${out}${err}")
endif()

execute_process(COMMAND ${HSFANIM} ${COMMAND} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "hsfanim ${COMMAND} --help failed")
endif()
file(READ ${PAGE} source)
# Read the page as text: roff's \- is a hyphen, font escapes vanish.
string(REPLACE "\\-" "-" source "${source}")
string(REGEX REPLACE "\\\\f[BIRP]" "" source "${source}")
string(REGEX MATCHALL "(^|[ ,])--?[A-Za-z][A-Za-z-]*" options "${help}")
set(missing "")
foreach(o IN LISTS options)
  string(REGEX REPLACE "^[ ,]" "" o "${o}")
  string(FIND "${source}" "${o}" at)
  if(at EQUAL -1)
    list(APPEND missing "${o}")
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "${PAGE} does not document: ${missing}")
endif()
