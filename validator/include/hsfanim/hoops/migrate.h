// Migration: a file written by HOOPS (its XML dialect, alone or embedded in
// an HSF file) to well-formed animation XML with the same meaning.
//
// The pipeline: an HSF or other binary container is searched for its
// animation block (hsf.h; MIGRATE_HSF_BLOCK, or HOOPS_NO_ANIMDEF when there
// is none); the text is tokenized (dialect.h); the semantic changes are made
// and each is reported as a MIGRATE_* note where it applies (the list is in
// src/hoops/rewrite.cpp); the tree is written as XML (UTF-8, two-space
// indentation). Elements, attributes, keys and comments are all kept;
// declarations are not.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "hsfanim/diag/sink.h"
#include "hsfanim/hoops/dialect.h"

namespace hsfanim::hoops {

struct MigrateOptions {
    std::size_t max_file_size = std::size_t{256} << 20;  // LIMIT_FILE_SIZE above this
    DialectOptions dialect;
};

struct Migration {
    std::string xml;     // the migrated document
    bool from_container = false;  // the input was an HSF (or other binary) file
};

/// Migrates `bytes`, named `display_name` in diagnostics. Returns the XML, or
/// nullopt after reporting an error into `sink`; notes are reported either
/// way. Diagnostic locations lie inside the text that was tokenized: the
/// input itself, or for a container its animation block, under the name
/// "<display_name>@<offset>". Never throws for bad input (std::bad_alloc
/// aside); time and memory are linear in the input.
[[nodiscard]] std::optional<Migration> migrate(std::string_view bytes, const std::string& display_name,
                                               const MigrateOptions& options, diag::DiagnosticSink& sink);

}  // namespace hsfanim::hoops
