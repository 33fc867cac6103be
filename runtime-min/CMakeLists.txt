# hsfanim::rt — runtime-min: plays a compiled .hsfa. Depends on the generated
# schema header and the flatbuffers headers only (no flatbuffers library),
# builds without exceptions and RTTI; tests/runtime checks its symbols.
add_library(hsfanim_rt STATIC
  src/integrity.cpp
  src/program.cpp
  src/clock.cpp
  src/curves.cpp
  src/quat.cpp
  src/keys.cpp
  src/ticks.cpp
  src/channels.cpp
  src/camera.cpp
  src/sensors.cpp
  src/player.cpp)
add_library(hsfanim::rt ALIAS hsfanim_rt)
target_include_directories(hsfanim_rt PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Installed as hsfanim::runtime (cmake/package.cmake).
set_target_properties(hsfanim_rt PROPERTIES EXPORT_NAME runtime)
target_link_libraries(hsfanim_rt PUBLIC hsfanim::schema_fbs)
target_compile_options(hsfanim_rt PRIVATE -fno-exceptions -fno-rtti)
hsfanim_warnings(hsfanim_rt)

# The embedding example, built with the library (CI builds everything).
add_executable(hsfanim_rt_host examples/host.cpp)
target_link_libraries(hsfanim_rt_host PRIVATE hsfanim::rt)
target_compile_options(hsfanim_rt_host PRIVATE -fno-exceptions -fno-rtti)
hsfanim_warnings(hsfanim_rt_host)
