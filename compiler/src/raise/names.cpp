// The lookups are the checker's own (check::Resolved::find_animation, fed
// the binary's names and parents), so a reference written here resolves when
// the XML is compiled exactly as it resolved when it was chosen.
#include "names.h"

#include "hsfanim/check/target.h"
#include "text.h"
#include "vectors.h"

namespace hsfanim::raise {

AnimationNames::AnimationNames(const fb::Document& doc) {
    const auto* animations = doc.animations();
    const std::size_t n = len(animations);
    resolved_.animations.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const fb::Animation* a = at(animations, i);
        check::ResolvedAnimation& r = resolved_.animations[i];
        r.name = a->name() == nullptr ? std::string() : a->name()->str();
        r.parent = a->parent();
        if (!r.name.empty()) resolved_.animation_by_name.emplace(r.name, static_cast<int>(i));
    }
}

bool AnimationNames::written_name(std::size_t i, std::string& out, Why& why) const {
    const std::string& full = name(i);
    out = full;
    if (full.empty()) return true;
    int p = resolved_.animations[i].parent;
    while (p >= 0 && name(static_cast<std::size_t>(p)).empty())
        p = resolved_.animations[static_cast<std::size_t>(p)].parent;
    if (p < 0) return true;
    const std::string prefix = name(static_cast<std::size_t>(p)) + "/";
    if (full.size() <= prefix.size() || full.compare(0, prefix.size(), prefix) != 0) {
        return why.fail("animation " + std::to_string(i) + " is named '" + full +
                        "', which does not continue the name of the animation it is nested in, '" +
                        name(static_cast<std::size_t>(p)) + "'");
    }
    out = full.substr(prefix.size());
    return true;
}

std::optional<std::string> AnimationNames::instance_of(std::size_t i, std::size_t source) const {
    const std::string& full = name(source);
    if (full.empty()) return std::nullopt;
    const int scope = resolved_.animations[i].parent;
    std::vector<std::string> candidates = {full};
    for (int s = scope; s >= 0; s = resolved_.animations[static_cast<std::size_t>(s)].parent) {
        const std::string& outer = name(static_cast<std::size_t>(s));
        if (!outer.empty() && full.size() > outer.size() + 1 && full.compare(0, outer.size(), outer) == 0 &&
            full[outer.size()] == '/') {
            candidates.push_back(full.substr(outer.size() + 1));
        }
    }
    for (const std::string& c : candidates) {
        // find_animation drops one leading "ANIM:", so a name that starts with it needs another.
        for (const std::string& text : {c, "ANIM:" + c}) {
            if (resolved_.find_animation(text, scope) == static_cast<int>(source)) return text;
        }
    }
    return std::nullopt;
}

std::optional<std::string> AnimationNames::reference(std::size_t a) const {
    const std::string& full = name(a);
    if (full.empty()) return std::nullopt;
    for (const std::string& text : {"ANIM:" + full, "ANIM:ANIM:" + full}) {
        // As lowering reads a sensor's Target (compiler/src/lower/plan.cpp, reference()).
        const check::TargetRef ref = check::parse_target(trim(text));
        if (resolved_.find_animation(trim(ref.descriptor)) == static_cast<int>(a)) return text;
    }
    return std::nullopt;
}

}  // namespace hsfanim::raise
