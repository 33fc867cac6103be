# The schema-evolution checks (schema/history/README.md): schema/hsfanim.fbs
# against every frozen schema/history/hsfanim_v<MAJOR>.fbs, with flatc
# --conform and with schema_evolution (the never-delete check, proven on the
# hand-made pairs of cases/), and the frozen binaries of corpus/binary/v1/
# played and decoded with today's runtime and schema.

# schema_evolution links flatbuffers' schema parser (libflatbuffers), which
# nothing else here does (schema/CMakeLists.txt: the generated code needs only
# the headers).
find_package(flatbuffers CONFIG NAMES FlatBuffers flatbuffers QUIET)
set(flatbuffers_lib "")
foreach(candidate flatbuffers::flatbuffers_shared flatbuffers::flatbuffers)
  if(NOT flatbuffers_lib AND TARGET ${candidate})
    set(flatbuffers_lib ${candidate})
  endif()
endforeach()
if(NOT flatbuffers_lib)
  find_library(HSFANIM_FLATBUFFERS_LIBRARY flatbuffers REQUIRED)
  set(flatbuffers_lib ${HSFANIM_FLATBUFFERS_LIBRARY})
endif()
add_executable(schema_evolution schema_evolution.cpp)
hsfanim_warnings(schema_evolution)
target_link_libraries(schema_evolution PRIVATE ${flatbuffers_lib})

set(schema ${PROJECT_SOURCE_DIR}/schema/hsfanim.fbs)
set(v1_schema ${PROJECT_SOURCE_DIR}/schema/history/hsfanim_v1.fbs)
set(v1_binaries ${PROJECT_SOURCE_DIR}/corpus/binary/v1)
find_program(FLATC flatc REQUIRED)

add_test(NAME schema.v1.flatc_conform
         COMMAND ${FLATC} --binary --schema -o ${CMAKE_CURRENT_BINARY_DIR}/conform --conform ${v1_schema} ${schema})
add_test(NAME schema.v1.never_delete COMMAND schema_evolution ${v1_schema} ${schema})
add_test(NAME schema.v1.frozen_set COMMAND ${CMAKE_COMMAND} -DMODE=check -P ${CMAKE_CURRENT_SOURCE_DIR}/freeze_v1.cmake)
add_test(NAME schema.v1.binaries_play
         COMMAND ${CMAKE_COMMAND} -DHSFANIM=$<TARGET_FILE:hsfanim> -DCORPUS=${v1_binaries} -DEXT=hsfa
                 -DUPDATE_TARGET=freeze-schema-v1 -P ${PROJECT_SOURCE_DIR}/tests/runtime/play_goldens.cmake)
add_test(NAME schema.v1.binaries_flatc_decode
         COMMAND ${CMAKE_COMMAND} -DFLATC=${FLATC} -DSCHEMA=${schema} -DCORPUS=${v1_binaries}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/decode -P ${CMAKE_CURRENT_SOURCE_DIR}/flatc_decode.cmake)

# Freezes v1 (once, when it is released; FORCE=ON in the environment to
# freeze again): freeze_v1.cmake.
add_custom_target(freeze-schema-v1
  COMMAND ${CMAKE_COMMAND} -DHSFANIM=$<TARGET_FILE:hsfanim> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/freeze-v1
          -P ${CMAKE_CURRENT_SOURCE_DIR}/freeze_v1.cmake
  DEPENDS hsfanim
  COMMENT "Freezing schema/history/hsfanim_v1.fbs and corpus/binary/v1/"
  VERBATIM)

# The never-delete check on hand-made pairs: cases/base.fbs (OLD) against
# cases/<case>.fbs (NEW). Each violation must be reported (exit 1) with a line
# naming it; each allowed change must pass (exit 0).
# schema_case(NAME EXIT status MATCH regex)
function(schema_case name)
  cmake_parse_arguments(C "" "EXIT;MATCH" "" ${ARGN})
  add_test(NAME schema.case.${name}
           COMMAND ${CMAKE_COMMAND} -DPROG=$<TARGET_FILE:schema_evolution>
                   "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/cases/base.fbs|${CMAKE_CURRENT_SOURCE_DIR}/cases/${name}.fbs"
                   -DEXIT=${C_EXIT} "-DMATCH=${C_MATCH}" -P ${PROJECT_SOURCE_DIR}/tests/cmake/expect.cmake)
endfunction()
schema_case(field_deleted EXIT 1 MATCH "table cases.Shape: field 'color' \\(id 2\\): deleted")
schema_case(field_deleted_last EXIT 1 MATCH "table cases.Shape: field 'tags' \\(id 6\\): deleted")
schema_case(deprecated_deleted EXIT 1 MATCH "table cases.Shape: field 'legacy' \\(id 4\\): deleted")
schema_case(field_reordered EXIT 1 MATCH "field 'name' \\(id 0\\): moved to id 1.*field 'origin' \\(id 1\\): moved to id 0")
schema_case(field_retyped EXIT 1 MATCH "field 'weight' \\(id 5\\): type changed from float to double")
schema_case(field_enum_to_scalar EXIT 1 MATCH "field 'color' \\(id 2\\): type changed from cases.Color to ubyte")
schema_case(field_renamed EXIT 1 MATCH "field 'weight' \\(id 5\\): renamed to 'mass'")
schema_case(default_changed EXIT 1 MATCH "field 'weight' \\(id 5\\): default changed from 1")
schema_case(field_made_required EXIT 1 MATCH "field 'name' \\(id 0\\): made required")
schema_case(required_appended EXIT 1 MATCH "new field 'id' \\(id 7\\): is required")
schema_case(struct_field_appended EXIT 1 MATCH "struct cases.Point: size changed from 8 to 12 bytes.*field 'z' \\(offset 8\\): added")
schema_case(struct_field_retyped EXIT 1 MATCH "struct cases.Point: field 'y' \\(offset 4\\): type changed from float to int")
schema_case(struct_field_renamed EXIT 1 MATCH "struct cases.Point: field 'x' \\(offset 0\\): renamed to 'u'")
schema_case(struct_reordered EXIT 1 MATCH "field 'x' \\(offset 0\\): moved to offset 4.*field 'y' \\(offset 4\\): moved to offset 0")
schema_case(struct_removed EXIT 1 MATCH "struct cases.Point: missing.*field 'origin' \\(id 1\\): type changed from cases.Point to cases.Point2")
schema_case(table_removed EXIT 1 MATCH "table cases.Scene: missing.*root_type changed from 'cases.Scene' to 'cases.Shape'")
schema_case(enum_value_removed EXIT 1 MATCH "enum cases.Color: value 'Blue' \\(2\\): removed")
schema_case(enum_value_changed EXIT 1 MATCH "enum cases.Color: value 'Blue' \\(2\\): value changed to 3")
schema_case(enum_value_renamed EXIT 1 MATCH "enum cases.Color: value 'Blue' \\(2\\): renamed to 'Navy'")
schema_case(enum_type_changed EXIT 1 MATCH "enum cases.Flags: underlying type changed from ubyte to ushort")
schema_case(flags_reordered EXIT 1 MATCH "enum cases.Flags: value 'Visible' \\(1\\): value changed to 2")
schema_case(root_changed EXIT 1 MATCH "root_changed.fbs: root_type changed from 'cases.Scene' to 'cases.Shape'")
schema_case(identifier_changed EXIT 1 MATCH "file_identifier changed from \"CASE\" to \"CAS2\"")
schema_case(namespace_changed EXIT 1 MATCH "table cases.Shape: missing.*enum cases.Color: missing")
schema_case(field_appended EXIT 0 MATCH "^OK\n$")
schema_case(field_deprecated EXIT 0 MATCH "^OK\n$")
schema_case(enum_value_appended EXIT 0 MATCH "^OK\n$")
schema_case(new_types EXIT 0 MATCH "^OK\n$")
schema_case(explicit_ids EXIT 0 MATCH "^OK\n$")
schema_case(same EXIT 0 MATCH "^OK\n$")
schema_case(malformed EXIT 2 MATCH "malformed.fbs: does not parse")
