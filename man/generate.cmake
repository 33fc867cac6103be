# cmake -DHSFANIM=prog -DIN=page.in -DOUT=page -P generate.cmake
# Fills @DIAGNOSTICS@ with `hsfanim explain --roff`, the catalogue as roff.
execute_process(COMMAND ${HSFANIM} explain --roff OUTPUT_VARIABLE diagnostics RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "hsfanim explain --roff failed")
endif()
file(READ "${IN}" page)
string(REPLACE "@DIAGNOSTICS@\n" "${diagnostics}" page "${page}")
file(WRITE "${OUT}" "${page}")
