// The first reason raising failed, kept for the caller. Internal to
// hsfanim::raise.
#pragma once

#include <string>
#include <utility>

namespace hsfanim::raise {

class Why {
public:
    /// Records `message` unless a reason is already recorded; returns false,
    /// so that a check can `return why.fail(...)`.
    bool fail(std::string message) {
        if (message_.empty()) message_ = std::move(message);
        return false;
    }
    [[nodiscard]] bool failed() const { return !message_.empty(); }
    [[nodiscard]] const std::string& message() const { return message_; }

private:
    std::string message_;
};

}  // namespace hsfanim::raise
