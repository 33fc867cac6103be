// The streaming XML reader behind load(): libxml2 SAX2 events (with the XSD
// validator plugged into the same stream) turned into the document model.
// Internal to hsfanim::model; load.h is the public entry point.
#pragma once

#include <optional>
#include <string_view>

#include "hsfanim/diag/sink.h"
#include "hsfanim/model/document.h"
#include "hsfanim/model/load.h"

// libxml2 types stay out of every header but this internal one's users.
struct _xmlSchema;

namespace hsfanim::model {

/// How many of libxml2's allocations have failed on this thread so far
/// (load.cpp routes them all through counting hooks before libxml2 starts).
[[nodiscard]] unsigned long libxml_allocation_failures();

/// Parses `source` (already size-checked, encoding-checked UTF-8) with
/// `schema` (may be null: no XSD pass). Returns the model when the input is
/// well-formed and the parse was not stopped.
[[nodiscard]] std::optional<Document> read_xml(const diag::SourcePtr& source, _xmlSchema* schema,
                                               const LoadOptions& options, diag::DiagnosticSink& sink);

}  // namespace hsfanim::model
