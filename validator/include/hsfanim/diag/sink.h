// DiagnosticSink: where every library reports what it finds.
//
// The sink applies the user's policy (ignored codes, severity overrides,
// -Werror), folds repeated identical findings, and caps how many are kept.
// One sink per input file; a sink is not thread-safe.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "hsfanim/diag/diagnostic.h"

namespace hsfanim::diag {

struct SinkOptions {
    std::vector<Code> ignore;                          // --ignore CODE
    std::vector<std::pair<Code, Severity>> overrides;  // --severity CODE=LEVEL
    bool werror = false;                               // -Werror: warnings count as errors
    std::size_t max_issues = 0;                        // keep at most this many; 0 = all
    // Identical findings (same code and message) after this many are folded
    // into the last kept one, whose `repeats` counts them.
    std::size_t fold_after = 3;
};

class DiagnosticSink;

/// What report() returns: lets the caller attach notes to the diagnostic it
/// just reported. Does nothing when the diagnostic was filtered out. Valid
/// only until the next report() on the same sink.
class Reported {
public:
    Reported& note(Location where, std::string message);
    [[nodiscard]] bool kept() const { return diag_ != nullptr; }

private:
    friend class DiagnosticSink;
    explicit Reported(Diagnostic* d) : diag_(d) {}
    Diagnostic* diag_;
};

class DiagnosticSink {
public:
    explicit DiagnosticSink(SinkOptions options = {});

    /// Reports `code` at `where`, formatting its catalogue template with
    /// `args`. `path` is the structural path of the node, when known.
    Reported report(Code code, Location where, std::vector<std::string> args = {},
                    std::string path = {});

    /// Severity `code` gets under this sink's options (nullopt-like: ignored
    /// codes report `ignored() == true`).
    [[nodiscard]] Severity effective_severity(Code code) const;
    [[nodiscard]] bool ignored(Code code) const;

    /// Kept diagnostics, sorted by source position (stable) once finish() ran.
    [[nodiscard]] const std::vector<Diagnostic>& diagnostics() const { return kept_; }
    /// Sorts the kept diagnostics by position; call once all reports are in.
    void finish();

    /// Counts include folded and dropped (over max_issues) diagnostics, not
    /// ignored ones.
    [[nodiscard]] std::size_t errors() const { return errors_; }
    [[nodiscard]] std::size_t warnings() const { return warnings_; }
    [[nodiscard]] std::size_t notes() const { return notes_; }
    /// Diagnostics not kept because of max_issues.
    [[nodiscard]] std::size_t dropped() const { return dropped_; }
    [[nodiscard]] bool has_errors() const { return errors_ > 0; }
    /// True when a diagnostic of this phase was reported (even if ignored).
    [[nodiscard]] bool saw_phase(Phase p) const { return (phases_seen_ >> static_cast<unsigned>(p)) & 1U; }

    [[nodiscard]] const SinkOptions& options() const { return options_; }

private:
    SinkOptions options_;
    std::vector<Diagnostic> kept_;
    struct Fold {
        std::size_t count = 0;  // kept diagnostics with this code and message
        std::size_t last = 0;   // index in kept_ of the last of them
    };
    std::unordered_map<std::string, Fold> folds_;  // key: id '\0' message
    std::size_t errors_ = 0, warnings_ = 0, notes_ = 0, dropped_ = 0;
    unsigned phases_seen_ = 0;
};

}  // namespace hsfanim::diag
