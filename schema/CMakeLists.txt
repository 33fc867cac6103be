# The schemas: hsfanim.xsd (XML grammar, embedded in the program) and
# hsfanim.fbs (binary format, C++ generated at build time). No C++ logic
# lives here.

# hsfanim::schema_xsd — one function returning the embedded XSD text.
set(_xsd ${CMAKE_CURRENT_SOURCE_DIR}/hsfanim.xsd)
set(_xsd_cpp ${CMAKE_CURRENT_BINARY_DIR}/hsfanim_xsd.cpp)
add_custom_command(
  OUTPUT ${_xsd_cpp}
  COMMAND ${CMAKE_COMMAND} -DIN=${_xsd} -DOUT=${_xsd_cpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_xsd.cmake
  DEPENDS ${_xsd} ${CMAKE_CURRENT_SOURCE_DIR}/embed_xsd.cmake
  COMMENT "Embedding hsfanim.xsd")
add_library(hsfanim_schema_xsd STATIC ${_xsd_cpp})
add_library(hsfanim::schema_xsd ALIAS hsfanim_schema_xsd)
target_include_directories(hsfanim_schema_xsd PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)

# hsfanim::schema_fbs — the generated C++ of hsfanim.fbs (INTERFACE: the
# generated header's directory and the flatbuffers headers, both SYSTEM).
# The header is generated at build time, never committed: flatc 2.0.8's output
# static_asserts the exact flatbuffers version, so generating keeps the two in
# step. Only the plain builder/accessor API is generated (no --gen-object-api):
# runtime-min builds with -fno-exceptions -fno-rtti and links no flatbuffers
# library, and nothing here links one either.
# Debian installs FlatBuffersConfig.cmake, which find_package(flatbuffers)
# alone would not find on a case-sensitive file system.
find_package(flatbuffers CONFIG NAMES FlatBuffers flatbuffers QUIET)
if(TARGET flatbuffers::flatc)
  set(HSFANIM_FLATC $<TARGET_FILE:flatbuffers::flatc>)
else()
  find_program(HSFANIM_FLATC_PROGRAM flatc REQUIRED)
  set(HSFANIM_FLATC ${HSFANIM_FLATC_PROGRAM})
endif()
set(_fb_include "")
foreach(_fb_target flatbuffers::flatbuffers flatbuffers::flatbuffers_shared)
  if(NOT _fb_include AND TARGET ${_fb_target})
    get_target_property(_fb_include ${_fb_target} INTERFACE_INCLUDE_DIRECTORIES)
  endif()
endforeach()
if(NOT _fb_include)
  find_path(_fb_include flatbuffers/flatbuffers.h REQUIRED)
endif()

set(_fbs ${CMAKE_CURRENT_SOURCE_DIR}/hsfanim.fbs)
set(_fbs_dir ${CMAKE_CURRENT_BINARY_DIR}/include)
set(_fbs_h ${_fbs_dir}/hsfanim/fb/hsfanim_generated.h)
add_custom_command(
  OUTPUT ${_fbs_h}
  COMMAND ${HSFANIM_FLATC} --cpp --scoped-enums -o ${_fbs_dir}/hsfanim/fb ${_fbs}
  DEPENDS ${_fbs}
  COMMENT "Generating hsfanim_generated.h from hsfanim.fbs"
  VERBATIM)
add_custom_target(hsfanim_schema_fbs_generate DEPENDS ${_fbs_h})
add_library(hsfanim_schema_fbs INTERFACE)
add_library(hsfanim::schema_fbs ALIAS hsfanim_schema_fbs)
add_dependencies(hsfanim_schema_fbs hsfanim_schema_fbs_generate)
target_include_directories(hsfanim_schema_fbs SYSTEM INTERFACE $<BUILD_INTERFACE:${_fbs_dir}> ${_fb_include}
                                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(hsfanim_schema_fbs PROPERTIES EXPORT_NAME schema_fbs)
set(HSFANIM_GENERATED_HEADER ${_fbs_h} CACHE INTERNAL "The generated C++ of hsfanim.fbs")

if(HSFANIM_INSTALL)
  install(FILES hsfanim.xsd hsfanim.fbs DESTINATION ${CMAKE_INSTALL_DATADIR}/hsfanim)
endif()
