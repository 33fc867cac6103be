# runtime-min's own test executables (its unit tests are tests/runtime/*_test.cpp
# in hsfanim_unit_tests).

# Allocation counting replaces the global operator new, so it has an
# executable of its own.
hsfanim_add_test(hsfanim_rt_alloc_tests ${CMAKE_CURRENT_SOURCE_DIR}/alloc/no_allocation_test.cpp)
target_link_libraries(hsfanim_rt_alloc_tests PRIVATE hsfanim::rt hsfanim::check hsfanim::lower hsfanim::schema_fbs)

# The library needs nothing but libc, libstdc++, libgcc and libm.
find_program(HSFANIM_NM nm)
if(HSFANIM_NM)
  add_test(NAME runtime.symbols
           COMMAND ${CMAKE_COMMAND} -DNM=${HSFANIM_NM} -DLIB=$<TARGET_FILE:hsfanim_rt>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/symbols.cmake)
endif()

# play goldens: <case>.play beside every corpus/valid case.
add_test(NAME runtime.play_goldens
         COMMAND ${CMAKE_COMMAND} -DHSFANIM=$<TARGET_FILE:hsfanim> -DCORPUS=${PROJECT_SOURCE_DIR}/corpus/valid
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/play_goldens.cmake)
add_custom_target(update-play-goldens
  COMMAND ${CMAKE_COMMAND} -DHSFANIM=$<TARGET_FILE:hsfanim> -DCORPUS=${PROJECT_SOURCE_DIR}/corpus/valid -DUPDATE=1
          -P ${CMAKE_CURRENT_SOURCE_DIR}/play_goldens.cmake
  DEPENDS hsfanim
  COMMENT "Rewriting the play goldens")
