# hsfanim::diag — diagnostics: catalogue, sink, renderers.
add_library(hsfanim_diag STATIC
  src/diag/source.cpp
  src/diag/diagnostic.cpp
  src/diag/sink.cpp
  src/diag/render_text.cpp
  src/diag/render_json.cpp
  src/diag/render_sarif.cpp
  src/diag/json_writer.cpp)
add_library(hsfanim::diag ALIAS hsfanim_diag)
target_include_directories(hsfanim_diag PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hsfanim_diag PRIVATE fmt::fmt)
hsfanim_warnings(hsfanim_diag)

# hsfanim::model — XML bytes to the document model (libxml2 private).
add_library(hsfanim_model STATIC
  src/model/document.cpp
  src/model/vocabulary.cpp
  src/model/item_parser.cpp
  src/model/xml_reader.cpp
  src/model/load.cpp)
add_library(hsfanim::model ALIAS hsfanim_model)
target_include_directories(hsfanim_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hsfanim_model PUBLIC hsfanim::diag PRIVATE PkgConfig::LIBXML2 hsfanim::schema_xsd fmt::fmt)
hsfanim_warnings(hsfanim_model)

# hsfanim::check — the semantic rules on the model.
add_library(hsfanim_check STATIC
  src/check/check.cpp
  src/check/labels.cpp
  src/check/resolve.cpp
  src/check/interpolator_traits.cpp
  src/check/sensor_vocabulary.cpp
  src/check/target.cpp
  src/check/suggest.cpp
  src/check/rules_structure.cpp
  src/check/rules_timing.cpp
  src/check/rules_keys.cpp
  src/check/rules_animations.cpp
  src/check/rules_references.cpp
  src/check/rules_instancing.cpp
  src/check/rules_sensors.cpp
  src/check/rules_limits.cpp
  src/check/player_counts.cpp
  src/check/streamed_keys.cpp
  src/check/rules_hoops.cpp)
add_library(hsfanim::check ALIAS hsfanim_check)
target_include_directories(hsfanim_check PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hsfanim_check PUBLIC hsfanim::model PRIVATE fmt::fmt)
hsfanim_warnings(hsfanim_check)

# hsfanim::hoops — HOOPS's own XML dialect (tokenizer, HSF embedding) and the
# migration to well-formed animation XML. No libxml2: the dialect is not XML.
add_library(hsfanim_hoops STATIC
  src/hoops/dialect.cpp
  src/hoops/hsf.cpp
  src/hoops/rewrite.cpp
  src/hoops/writer.cpp
  src/hoops/migrate.cpp)
add_library(hsfanim::hoops ALIAS hsfanim_hoops)
target_include_directories(hsfanim_hoops PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hsfanim_hoops PUBLIC hsfanim::diag)
hsfanim_warnings(hsfanim_hoops)
