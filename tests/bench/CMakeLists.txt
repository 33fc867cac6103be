# Benchmark inputs: hsfanim_generate writes deterministic, realistic documents
# of a requested size (keyframes, markup, tree); tests/bench/sizes measures the
# binary format with them. The test below keeps every shape lint-clean.
add_executable(hsfanim_generate generate.cpp)
target_link_libraries(hsfanim_generate PRIVATE fmt::fmt)
hsfanim_warnings(hsfanim_generate)

add_test(NAME bench.generate
         COMMAND ${CMAKE_COMMAND} -DGENERATE=$<TARGET_FILE:hsfanim_generate> -DHSFANIM=$<TARGET_FILE:hsfanim>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -P ${CMAKE_CURRENT_SOURCE_DIR}/generate_test.cmake)
set_tests_properties(bench.generate PROPERTIES LABELS bench TIMEOUT 60)
