configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/hsfanim/version.h @ONLY)

# hsfanim::lower — the checked document model to the compiled binary (.hsfa).
# The only code that writes FlatBuffers; header-only flatbuffers, no library.
add_library(hsfanim_lower STATIC
  src/lower/lower.cpp
  src/lower/refusal.cpp
  src/lower/targets.cpp
  src/lower/keys.cpp
  src/lower/plan.cpp
  src/lower/emit.cpp)
add_library(hsfanim::lower ALIAS hsfanim_lower)
target_include_directories(hsfanim_lower PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hsfanim_lower PUBLIC hsfanim::check PRIVATE hsfanim::schema_fbs hsfanim::rt)
hsfanim_warnings(hsfanim_lower)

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
  tool/play.cpp)
target_include_directories(hsfanim PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(hsfanim PRIVATE hsfanim::check hsfanim::lower hsfanim::rt hsfanim::schema_fbs
                                      nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
hsfanim_warnings(hsfanim)

if(HSFANIM_INSTALL)
  install(TARGETS hsfanim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
