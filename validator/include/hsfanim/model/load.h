// Reading an animation document: bytes plus a display name in, a Document out.
//
// One streaming pass (libxml2 SAX2, from memory) checks well-formedness,
// validates against the embedded XSD and builds the model. libxml2 is
// configured for untrusted input: no network, no entity expansion, no DTD
// or external entity loading (any DOCTYPE stops the parse with XML_DOCTYPE),
// a cap on nesting depth and on input size.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "hsfanim/diag/sink.h"
#include "hsfanim/model/document.h"

namespace hsfanim::model {

/// Takes the keys of each interpolator and the ticks of each Timeline as
/// its element ends, so that a reader of a large document need not hold all
/// of them at once (lint: the rules judge them there, check::StreamedKeys).
/// Every other user of the model (the compiler, decompile, migrate) loads
/// with none and keeps them.
class KeyConsumer {
public:
    /// Called once per interpolator element, in document order, as it ends:
    /// `ip` is bound and parsed (keys, numbers, extras, `malformed`), `owner`
    /// is the Animation holding it, with its attributes and the Timelines
    /// written before `ip` (those after it come later), and `doc` is the
    /// document read so far (its source complete). Returns true when the
    /// reader may free ip's keys (Interpolator::drop_keys), false to keep
    /// them in the model. May throw (bad_alloc): the load then throws it.
    virtual bool take(const Document& doc, const Animation& owner, const Interpolator& ip) = 0;
    /// The same for a Timeline element: true lets the reader free all but
    /// its first and last entries (Timeline::drop_entries).
    virtual bool take(const Document& doc, const Animation& owner, const Timeline& t) = 0;

protected:
    ~KeyConsumer() = default;
};

struct LoadOptions {
    std::size_t max_file_size = std::size_t{256} << 20;  // LIMIT_FILE_SIZE above this
    unsigned max_depth = 64;                              // LIMIT_DEPTH above this
    bool validate_schema = true;                          // run the XSD pass
    // An XSD text to use instead of the embedded one (experiments, tests of
    // the schema-failure path). Empty: the embedded schema.
    std::string schema_override;
    // Given each interpolator's keys as its element ends; null: none, every key is kept.
    KeyConsumer* key_consumer = nullptr;
};

/// Prepares libxml2 and compiles the schema. Call once from the main thread
/// before loading from several threads (libxml2 2.9.14 initialises its schema
/// type tables lazily and racily). Returns false, reporting INTERNAL_ERROR,
/// when the schema does not compile; no document is then ever "valid".
[[nodiscard]] bool initialize(const LoadOptions& options, diag::DiagnosticSink& sink);

/// Reads `bytes` under the name `display_name`. Returns the document when the
/// input is well-formed XML (schema errors are reported, and the model is
/// still built so that the semantic checks can run); nullopt when it is not,
/// or when a limit or a DOCTYPE stopped the parse. Thread-safe after
/// initialize(): each call has its own parser state.
[[nodiscard]] std::optional<Document> load(std::string_view bytes, std::string display_name,
                                           const LoadOptions& options,
                                           diag::DiagnosticSink& sink);

/// load() for bytes the caller gives up: the document's source keeps them,
/// so a large input is held once, not twice.
[[nodiscard]] std::optional<Document> load_owned(std::string bytes, std::string display_name,
                                                 const LoadOptions& options, diag::DiagnosticSink& sink);

/// Reads a file (or "-" for standard input) with a size cap, then load()s
/// it. I/O problems are IO_CANNOT_READ / LIMIT_FILE_SIZE; `io_error` is set
/// to true for them (so the caller can exit 3).
[[nodiscard]] std::optional<Document> load_file(const std::string& path, const LoadOptions& options,
                                                diag::DiagnosticSink& sink, bool* io_error = nullptr);

}  // namespace hsfanim::model
