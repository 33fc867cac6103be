# cmake -DIN=hsfanim.xsd -DOUT=hsfanim_xsd.cpp -P embed_xsd.cmake
# Writes a C++ source whose xsd() returns the schema's text, so the program
# needs no data files at run time.
file(READ "${IN}" text)
string(FIND "${text}" ")hsfanim_xsd\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "hsfanim.xsd contains the raw-string delimiter")
endif()
file(WRITE "${OUT}.tmp"
  "// Generated from hsfanim.xsd by embed_xsd.cmake; do not edit.\n"
  "#include \"hsfanim/schema/xsd.h\"\n"
  "namespace hsfanim::schema {\n"
  "std::string_view xsd() {\n"
  "    static constexpr char text[] = R\"hsfanim_xsd(${text})hsfanim_xsd\";\n"
  "    return {text, sizeof text - 1};\n"
  "}\n"
  "}  // namespace hsfanim::schema\n")
file(RENAME "${OUT}.tmp" "${OUT}")
