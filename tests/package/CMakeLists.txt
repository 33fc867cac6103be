# The installed package, used from outside (issue: packaging and build
# integration): consume.cmake installs this build and builds ./consumer.
if(NOT HSFANIM_INSTALL)
  return()
endif()
set(flags "")
if(HSFANIM_SANITIZE)
  set(flags "-fsanitize=${HSFANIM_SANITIZE}")  # the installed library was built with them
endif()
add_test(NAME package.consume
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -DCXX=${CMAKE_CXX_COMPILER} "-DCXX_FLAGS=${flags}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consume.cmake)
set_tests_properties(package.consume PROPERTIES LABELS package TIMEOUT 300 RUN_SERIAL TRUE)

add_test(NAME package.completion
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.sh ${PROJECT_SOURCE_DIR}/completion/hsfanim
                 $<TARGET_FILE:hsfanim>)
set_tests_properties(package.completion PROPERTIES LABELS package)
