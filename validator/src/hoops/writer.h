// The syntactic half of the migration: a dialect tree written as
// well-formed XML 1.0 (UTF-8, two-space indentation, one element per line,
// list items on the element's line separated by one space, attributes in
// their order, values and text escaped so that they mean the same
// characters: '&', '<', '>', '"' and tabs and line breaks in values;
// comments where they were, between elements).
#pragma once

#include <string>
#include <string_view>

#include "hsfanim/diag/sink.h"
#include "hsfanim/hoops/dialect.h"

namespace hsfanim::hoops {

/// Whether write_xml(doc) is XML that a reader with namespaces (libxml2, the
/// loader's) takes, beyond what the tokenizer ensures (characters, name
/// syntax, one root): every prefix of an element or attribute name is
/// declared by an `xmlns:p` in scope (or is `xml`); every namespace
/// declaration is one XML allows (no empty or reserved namespace, no
/// redeclared `xml` or `xmlns`, a namespace name that is a URI reference);
/// no two attributes of an element share an expanded name; and no start tag
/// is longer than XML readers buffer (libxml2: 10 MB). Otherwise reports
/// HOOPS_SYNTAX at the input position that causes it and returns false.
[[nodiscard]] bool check_writable(const DialectDocument& doc, diag::DiagnosticSink& sink);

/// The XML text of `doc`: its roots and comments (declarations are not
/// kept). Well-formed, with namespaces, when check_writable(doc) holds.
[[nodiscard]] std::string write_xml(const DialectDocument& doc);

/// `text` as the text of an XML comment, which cannot hold "--" or end in
/// '-': a space goes after every '-' that another follows, and after a
/// last '-'. Unchanged when it is already one.
[[nodiscard]] std::string xml_comment_text(std::string_view text);

}  // namespace hsfanim::hoops
