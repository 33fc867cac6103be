configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/hsfanim/version.h @ONLY)

# The one program. Each subcommand is a thin file of its own in tool/.
add_executable(hsfanim
  tool/main.cpp
  tool/options.cpp
  tool/inputs.cpp
  tool/report.cpp
  tool/lint.cpp
  tool/explain.cpp)
target_include_directories(hsfanim PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(hsfanim PRIVATE hsfanim::check Threads::Threads)
hsfanim_warnings(hsfanim)

if(HSFANIM_INSTALL)
  install(TARGETS hsfanim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
