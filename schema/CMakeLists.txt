# The schemas: hsfanim.xsd (XML grammar, embedded in the program) and,
# later, hsfanim.fbs (binary format). No C++ logic lives here.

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

if(HSFANIM_INSTALL)
  install(FILES hsfanim.xsd DESTINATION ${CMAKE_INSTALL_DATADIR}/hsfanim)
endif()
