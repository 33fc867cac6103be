configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/hsfanim/version.h @ONLY)

# hsfanim::lower — the checked document model to the compiled binary (.hsfa).
# The only code that writes FlatBuffers; header-only flatbuffers, no library.
add_library(hsfanim_lower STATIC
  src/lower/lower.cpp
  src/lower/refusal.cpp
  src/lower/targets.cpp
  src/lower/keys.cpp
  src/lower/plan.cpp
  src/lower/quantize.cpp
  src/lower/packing.cpp
  src/lower/emit.cpp)
add_library(hsfanim::lower ALIAS hsfanim_lower)
target_include_directories(hsfanim_lower PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hsfanim_lower PUBLIC hsfanim::check PRIVATE hsfanim::schema_fbs hsfanim::rt)
hsfanim_warnings(hsfanim_lower)

# hsfanim::raise — a verified compiled program back to animation XML (the
# inverse of lowering; `hsfanim decompile`). It reads through runtime-min and
# reuses the checker's tables and resolution, so that what it writes resolves
# as it was chosen.
add_library(hsfanim_raise STATIC
  src/raise/raise.cpp
  src/raise/text.cpp
  src/raise/numbers.cpp
  src/raise/writer.cpp
  src/raise/modifiers.cpp
  src/raise/names.cpp
  src/raise/targets.cpp
  src/raise/sharing.cpp
  src/raise/keys.cpp)
add_library(hsfanim::raise ALIAS hsfanim_raise)
target_include_directories(hsfanim_raise PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hsfanim_raise PUBLIC hsfanim::rt PRIVATE hsfanim::schema_fbs hsfanim::check)
hsfanim_warnings(hsfanim_raise)

# The pieces of `hsfanim plot` (tool/plot/), a library so that the unit tests
# reach them: recording playback, the chart model, layout and SVG writing.
add_library(hsfanim_plot STATIC
  tool/input_events.cpp
  tool/plot/svg_writer.cpp
  tool/plot/chart_layout.cpp
  tool/plot/playback_trace.cpp
  tool/plot/channels.cpp
  tool/plot/render_svg.cpp)
add_library(hsfanim::plot ALIAS hsfanim_plot)
target_include_directories(hsfanim_plot PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/tool>)
target_link_libraries(hsfanim_plot PUBLIC hsfanim::rt PRIVATE hsfanim::schema_fbs nlohmann_json::nlohmann_json)
hsfanim_warnings(hsfanim_plot)

# The one program. Each subcommand is a thin file of its own in tool/.
add_executable(hsfanim
  tool/main.cpp
  tool/options.cpp
  tool/inputs.cpp
  tool/report.cpp
  tool/front_end.cpp
  tool/lint.cpp
  tool/explain.cpp
  tool/atomic_file.cpp
  tool/compile.cpp
  tool/read_bytes.cpp
  tool/dump.cpp
  tool/decompile.cpp
  tool/play.cpp
  tool/migrate.cpp
  tool/plot.cpp)
target_include_directories(hsfanim PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include
                                           ${PROJECT_SOURCE_DIR}/validator/src)  # check/suggest.h: "did you mean"
target_link_libraries(hsfanim PRIVATE hsfanim::plot hsfanim::check hsfanim::lower hsfanim::raise hsfanim::hoops hsfanim::rt hsfanim::schema_fbs
                                      nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
hsfanim_warnings(hsfanim)

if(HSFANIM_INSTALL)
  install(TARGETS hsfanim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
