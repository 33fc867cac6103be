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

# hsfanim_rig writes the playback benchmark's input: N looping animations of
# three channels each.
add_executable(hsfanim_rig rig.cpp)
target_link_libraries(hsfanim_rig PRIVATE fmt::fmt)
hsfanim_warnings(hsfanim_rig)

# The scripts are too slow for CI (tests/bench/run takes minutes); their syntax is checked.
add_test(NAME bench.scripts COMMAND bash -n ${CMAKE_CURRENT_SOURCE_DIR}/run ${CMAKE_CURRENT_SOURCE_DIR}/sizes)
set_tests_properties(bench.scripts PROPERTIES LABELS bench)

# hsfanim_bench: the in-process benchmarks (Google Benchmark), run by
# tests/bench/run. CI only builds them and runs each once on tiny inputs
# (bench.smoke): never a timed assertion.
if(NOT HSFANIM_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found (Debian: libbenchmark-dev): hsfanim_bench is not built")
  return()
endif()
add_executable(hsfanim_bench
  bench_main.cpp
  inputs.cpp
  allocations.cpp
  lint_bench.cpp
  open_bench.cpp
  play_bench.cpp)
target_compile_definitions(hsfanim_bench PRIVATE HSFANIM_BENCH_XSD="${PROJECT_SOURCE_DIR}/schema/hsfanim.xsd")
target_link_libraries(hsfanim_bench PRIVATE benchmark::benchmark hsfanim::check hsfanim::lower hsfanim::rt
                                            hsfanim::schema_fbs hsfanim::schema_xsd PkgConfig::LIBXML2)
hsfanim_warnings(hsfanim_bench)

add_test(NAME bench.smoke
         COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:hsfanim_bench> -DGENERATE=$<TARGET_FILE:hsfanim_generate>
                 -DRIG=$<TARGET_FILE:hsfanim_rig> -DHSFANIM=$<TARGET_FILE:hsfanim>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/smoke -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.cmake)
set_tests_properties(bench.smoke PROPERTIES LABELS bench TIMEOUT 120)
