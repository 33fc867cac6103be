#include "hsfanim/diag/sink.h"

#include <algorithm>

namespace hsfanim::diag {

Reported& Reported::note(Location where, std::string message) {
    if (diag_ != nullptr) diag_->notes.push_back({std::move(where), std::move(message)});
    return *this;
}

DiagnosticSink::DiagnosticSink(SinkOptions options) : options_(std::move(options)) {}

bool DiagnosticSink::ignored(Code code) const {
    return std::find(options_.ignore.begin(), options_.ignore.end(), code) != options_.ignore.end();
}

Severity DiagnosticSink::effective_severity(Code code) const {
    Severity s = info(code).severity;
    for (const auto& [c, level] : options_.overrides) {
        if (c == code) s = level;
    }
    if (options_.werror && s == Severity::warning) s = Severity::error;
    return s;
}

Reported DiagnosticSink::report(Code code, Location where, std::vector<std::string> args, std::string path) {
    const CodeInfo& ci = info(code);
    phases_seen_ |= 1U << static_cast<unsigned>(ci.phase);
    if (ignored(code)) return Reported(nullptr);

    const Severity severity = effective_severity(code);
    switch (severity) {
        case Severity::error: ++errors_; break;
        case Severity::warning: ++warnings_; break;
        case Severity::note: ++notes_; break;
    }
    std::string message = format_message(ci.message, args);

    // Fold identical findings: after fold_after of them, count the rest on the last one.
    std::string key;
    if (options_.fold_after > 0) {
        key.reserve(message.size() + 8);
        key.append(ci.id).push_back('\0');
        key += message;
        auto it = folds_.find(key);
        if (it != folds_.end() && it->second.count >= options_.fold_after) {
            ++kept_[it->second.last].repeats;
            return Reported(nullptr);
        }
    }
    if (options_.max_issues != 0 && kept_.size() >= options_.max_issues) {
        ++dropped_;
        return Reported(nullptr);
    }
    Diagnostic d;
    d.code = code;
    d.severity = severity;
    d.location = std::move(where);
    d.message = std::move(message);
    d.path = std::move(path);
    kept_.push_back(std::move(d));
    if (options_.fold_after > 0) {
        Fold& f = folds_[std::move(key)];
        ++f.count;
        f.last = kept_.size() - 1;
    }
    return Reported(&kept_.back());
}

void DiagnosticSink::finish() {
    folds_.clear();  // sorting moves diagnostics; later reports start new folds
    std::stable_sort(kept_.begin(), kept_.end(), [](const Diagnostic& a, const Diagnostic& b) {
        // File-level diagnostics (no position) first, then by offset.
        if (a.location.known != b.location.known) return !a.location.known;
        return a.location.offset < b.location.offset;
    });
}

}  // namespace hsfanim::diag
