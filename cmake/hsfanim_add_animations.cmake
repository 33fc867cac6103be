# hsfanim_add_animations(TARGET <target> FILES <file.xml>...
#                        [OUTPUT_DIRECTORY <dir>] [OPTIONS <compile option>...])
#
# Compiles each animation XML file to <dir>/<name>.hsfa at build time
# (`hsfanim compile`, which runs lint's checks first: a file with errors
# fails the build with lint's diagnostics). <dir> defaults to
# ${CMAKE_CURRENT_BINARY_DIR}/animations. Each output depends on its XML
# file and on the hsfanim program, so an edited file (or a new compiler)
# recompiles and an untouched one does not. OPTIONS go to every compile
# (e.g. --quantize, -Werror).
#
# If <target> exists, it is built after the animations; otherwise a target of
# that name is created (built by default). Either way the list of outputs is
# in the target property HSFANIM_ANIMATIONS.
function(hsfanim_add_animations)
  cmake_parse_arguments(A "" "TARGET;OUTPUT_DIRECTORY" "FILES;OPTIONS" ${ARGN})
  if(NOT A_TARGET OR NOT A_FILES)
    message(FATAL_ERROR "hsfanim_add_animations: TARGET and FILES are required")
  endif()
  if(A_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "hsfanim_add_animations: unknown arguments ${A_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT A_OUTPUT_DIRECTORY)
    set(A_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/animations)
  endif()
  set(outputs "")
  foreach(file IN LISTS A_FILES)
    cmake_path(ABSOLUTE_PATH file BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE OUTPUT_VARIABLE xml)
    cmake_path(GET xml STEM stem)
    set(out ${A_OUTPUT_DIRECTORY}/${stem}.hsfa)
    if(out IN_LIST outputs)
      message(FATAL_ERROR "hsfanim_add_animations: two files compile to ${out}")
    endif()
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${A_OUTPUT_DIRECTORY}
      COMMAND hsfanim::hsfanim compile ${A_OPTIONS} ${xml} -o ${out}
      DEPENDS ${xml} $<TARGET_FILE:hsfanim::hsfanim>
      COMMENT "Compiling animation ${file}"
      VERBATIM)
    list(APPEND outputs ${out})
  endforeach()
  if(TARGET ${A_TARGET})
    set(anim_target ${A_TARGET}_hsfanim_animations)
    add_custom_target(${anim_target} DEPENDS ${outputs})
    add_dependencies(${A_TARGET} ${anim_target})
  else()
    set(anim_target ${A_TARGET})
    add_custom_target(${anim_target} ALL DEPENDS ${outputs})
  endif()
  set_property(TARGET ${A_TARGET} APPEND PROPERTY HSFANIM_ANIMATIONS ${outputs})
endfunction()
