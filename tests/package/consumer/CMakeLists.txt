# An out-of-tree project using the installed hsfanim package the way a host
# application would: compile its animations at build time, play them with
# the runtime. tests/package/consume.cmake builds and runs it.
cmake_minimum_required(VERSION 3.25)
project(hsfanim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(hsfanim 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hsfanim::runtime)
hsfanim_add_animations(TARGET consumer FILES door.xml OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/animations)
get_target_property(animations consumer HSFANIM_ANIMATIONS)
target_compile_definitions(consumer PRIVATE DOOR_HSFA="${animations}")
