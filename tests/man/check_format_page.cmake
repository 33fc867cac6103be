# cmake -DPAGE=man/hsfanim-format.5 -DXSD=schema/hsfanim.xsd [-DGROFF=groff] -P check_format_page.cmake
#
# Checks the format page hsfanim-format(5):
#   1. `groff -man -ww -z PAGE` prints nothing and succeeds;
#   2. every element and attribute the XSD declares (<xs:element name="...">,
#      <xs:attribute name="...">) appears in the page as a whole word, so that
#      a name added to the schema cannot go undocumented.
# The page is read as text: roff comments are dropped, \- is a hyphen, font
# escapes and \& vanish. XML comments in the XSD are dropped before reading
# its declarations. Fails naming every missing name.
cmake_minimum_required(VERSION 3.20)

foreach(var PAGE XSD)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "check_format_page.cmake: -D${var}=... is required")
  endif()
  if(NOT EXISTS "${${var}}")
    message(FATAL_ERROR "check_format_page.cmake: ${var} '${${var}}' does not exist")
  endif()
endforeach()

# ---- 1. groff finds nothing to warn about ------------------------------------
if(NOT GROFF)
  find_program(GROFF groff)
  if(NOT GROFF)
    message(FATAL_ERROR "check_format_page.cmake: groff not found (pass -DGROFF=...)")
  endif()
endif()
execute_process(COMMAND "${GROFF}" -man -ww -z "${PAGE}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT "${out}${err}" STREQUAL "")
  message(FATAL_ERROR "groff -man -ww -z ${PAGE} (exit ${rc}):\n${out}${err}")
endif()

# ---- 2. every name the XSD declares is in the page ----------------------------
file(READ "${XSD}" xsd)
# Drop XML comments: names mentioned in them are not declarations.
set(stripped "")
while(TRUE)
  string(FIND "${xsd}" "<!--" open)
  if(open EQUAL -1)
    string(APPEND stripped "${xsd}")
    break()
  endif()
  string(SUBSTRING "${xsd}" 0 ${open} before)
  string(APPEND stripped "${before}")
  string(SUBSTRING "${xsd}" ${open} -1 xsd)
  string(FIND "${xsd}" "-->" close)
  if(close EQUAL -1)
    message(FATAL_ERROR "${XSD}: unterminated XML comment")
  endif()
  math(EXPR close "${close} + 3")
  string(SUBSTRING "${xsd}" ${close} -1 xsd)
endwhile()

set(ws "[ \t\r\n]")
string(REGEX MATCHALL "<xs:element${ws}[^>]*name${ws}*=${ws}*\"[^\"]+\"" element_decls "${stripped}")
string(REGEX MATCHALL "<xs:attribute${ws}[^>]*name${ws}*=${ws}*\"[^\"]+\"" attribute_decls "${stripped}")

function(declared_names decls out)
  set(names "")
  foreach(d IN LISTS decls)
    string(REGEX REPLACE ".*name${ws}*=${ws}*\"([^\"]+)\"$" "\\1" n "${d}")
    list(APPEND names "${n}")
  endforeach()
  list(REMOVE_DUPLICATES names)
  list(SORT names)
  set(${out} "${names}" PARENT_SCOPE)
endfunction()
declared_names("${element_decls}" elements)
declared_names("${attribute_decls}" attributes)
list(LENGTH elements element_count)
list(LENGTH attributes attribute_count)
if(element_count EQUAL 0 OR attribute_count EQUAL 0)
  message(FATAL_ERROR "${XSD}: found ${element_count} element and ${attribute_count} attribute "
                      "declarations; expected some of each (is it the schema?)")
endif()

# The page as text. Lines are split on newlines only, so ';' stays literal.
file(READ "${PAGE}" roff)
string(REPLACE ";" "\\;" roff "${roff}")
string(REPLACE "\n" ";" lines "${roff}")
set(text "")
foreach(line IN LISTS lines)
  if(line MATCHES "^[.'][ \t]*\\\\\"")   # a comment line: .\" or '\"
    continue()
  endif()
  string(REGEX REPLACE "\\\\\".*$" "" line "${line}")  # a trailing \" comment
  string(APPEND text "${line}\n")
endforeach()
string(REPLACE "\\-" "-" text "${text}")
string(REPLACE "\\&" "" text "${text}")
string(REPLACE "\\(dq" "\"" text "${text}")
string(REGEX REPLACE "\\\\f(\\[[^]]*\\]|\\([A-Za-z0-9][A-Za-z0-9]|[A-Za-z0-9])" "" text "${text}")

function(missing_names names out)
  set(missing "")
  foreach(n IN LISTS names)
    string(REGEX REPLACE "([][+.*?()^$|\\\\])" "\\\\\\1" quoted "${n}")
    if(NOT text MATCHES "(^|[^A-Za-z0-9_])${quoted}([^A-Za-z0-9_]|$)")
      list(APPEND missing "${n}")
    endif()
  endforeach()
  set(${out} "${missing}" PARENT_SCOPE)
endfunction()
missing_names("${elements}" missing_elements)
missing_names("${attributes}" missing_attributes)

set(report "")
if(missing_elements)
  list(JOIN missing_elements ", " m)
  string(APPEND report "\n  elements: ${m}")
endif()
if(missing_attributes)
  list(JOIN missing_attributes ", " m)
  string(APPEND report "\n  attributes: ${m}")
endif()
if(NOT report STREQUAL "")
  message(FATAL_ERROR "${PAGE} does not document what ${XSD} declares:${report}")
endif()
message(STATUS "${PAGE}: groff clean; documents all ${element_count} elements and "
               "${attribute_count} attribute names of ${XSD}")
