find_package(doctest REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/hsfanim_add_test.cmake)

# Unit tests: every tests/<area>/*_test.cpp, in one doctest executable, one
# ctest test per doctest test case.
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cpp)
hsfanim_add_test(hsfanim_unit_tests ${unit_sources})
target_link_libraries(hsfanim_unit_tests PRIVATE hsfanim::check hsfanim::lower hsfanim::raise hsfanim::hoops hsfanim::rt
                                                 hsfanim::schema_fbs hsfanim::plot)
target_include_directories(hsfanim_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/validator/src ${PROJECT_SOURCE_DIR}/runtime-min/src)

# The golden corpus: every case under corpus/valid and corpus/invalid.
add_executable(corpus_runner support/corpus_runner.cpp)
hsfanim_warnings(corpus_runner)
find_program(XMLLINT xmllint REQUIRED)
# With flatc, every compiled valid case must also decode with the installed schema alone.
find_program(FLATC flatc)
set(corpus_flatc "")
if(FLATC)
  set(corpus_flatc --flatc ${FLATC} ${PROJECT_SOURCE_DIR}/schema/hsfanim.fbs)
endif()
add_test(NAME corpus COMMAND corpus_runner $<TARGET_FILE:hsfanim> ${PROJECT_SOURCE_DIR}/corpus
                             --xmllint ${XMLLINT} ${PROJECT_SOURCE_DIR}/schema/hsfanim.xsd ${corpus_flatc})
add_custom_target(update-goldens
  COMMAND corpus_runner $<TARGET_FILE:hsfanim> ${PROJECT_SOURCE_DIR}/corpus --update
  DEPENDS corpus_runner hsfanim
  COMMENT "Rewriting the corpus goldens")

add_subdirectory(cli)
add_subdirectory(hoops)
add_subdirectory(man)
add_subdirectory(runtime)
add_subdirectory(readme)
add_subdirectory(fuzz)
add_subdirectory(hostile)
add_subdirectory(package)
add_subdirectory(schema)
add_subdirectory(bench)
