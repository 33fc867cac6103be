#include "hsfanim/check/resolve.h"

#include <algorithm>

namespace hsfanim::check {
namespace {

using model::Animation;
using model::Attr;

template <class T>
Inherited<T> inherit(const Attr<T>& own, int self, const Inherited<T>* parent, T fallback) {
    if (own.present && own.value) return {*own.value, self, own.value_at};
    if (parent != nullptr) return *parent;
    return {fallback, -1, 0};
}

class Resolver {
public:
    explicit Resolver(Resolved& out) : out_(out) {}

    void add(const Animation& a, int parent, const model::TargetObject* enclosing) {
        const int self = static_cast<int>(out_.animations.size());
        out_.animations.emplace_back();
        ResolvedAnimation& r = out_.animations.back();
        r.node = &a;
        r.parent = parent;
        r.enclosing = enclosing;
        const ResolvedAnimation* p = parent >= 0 ? &out_.animations[static_cast<std::size_t>(parent)] : nullptr;
        r.depth = p != nullptr ? p->depth + 1 : 0;
        const std::string own = a.name.present ? a.name.text : std::string();
        // An unnamed animation adds no level to the names below it: its
        // children are named in the namespace of its nearest named ancestor.
        const ResolvedAnimation* named = p;
        while (named != nullptr && named->name.empty()) {
            const int up = named->parent;
            named = up >= 0 ? &out_.animations[static_cast<std::size_t>(up)] : nullptr;
        }
        r.name = (named != nullptr && !own.empty()) ? named->name + "/" + own : own;

        if (a.target.present && !a.target.text.empty()) {
            r.target = {a.target.text, self, a.target.value_at};
        } else if (p != nullptr) {
            r.target = p->target;
        } else if (enclosing != nullptr) {
            // An Animation inside a TargetObject targets that alias.
            if (enclosing->name.present && !enclosing->name.text.empty()) {
                r.target = {"TOB:" + enclosing->name.text, -1, enclosing->name.value_at};
            } else if (enclosing->path_attr.present) {
                r.target = {enclosing->path_attr.text, -1, enclosing->path_attr.value_at};
            }
        }
        r.loop = inherit(a.loop, self, p ? &p->loop : nullptr, std::int64_t{0});
        r.rloop = inherit(a.rloop, self, p ? &p->rloop : nullptr, std::int64_t{0});
        r.delay = inherit(a.delay, self, p ? &p->delay : nullptr, std::int64_t{0});
        r.active = inherit(a.active, self, p ? &p->active : nullptr, std::int64_t{1});
        r.current_tick = inherit(a.current_tick, self, p ? &p->current_tick : nullptr, std::int64_t{0});
        r.accel_time = inherit(a.accel_time, self, p ? &p->accel_time : nullptr, std::int64_t{0});
        r.decel_time = inherit(a.decel_time, self, p ? &p->decel_time : nullptr, std::int64_t{0});

        if (!r.name.empty()) out_.animation_by_name.emplace(r.name, self);
        if (p != nullptr) out_.animations[static_cast<std::size_t>(parent)].children.push_back(self);
        for (const Animation& c : a.children) add(c, self, enclosing);
    }

private:
    Resolved& out_;
};

}  // namespace

int Resolved::find_animation(std::string_view name, int scope) const {
    if (name.substr(0, 5) == "ANIM:") name.remove_prefix(5);
    while (scope >= 0) {
        const ResolvedAnimation& s = animations[static_cast<std::size_t>(scope)];
        if (!s.name.empty()) {
            std::string full = s.name;
            full += '/';
            full += name;
            if (auto it = animation_by_name.find(full); it != animation_by_name.end()) return it->second;
        }
        scope = s.parent;
    }
    if (auto it = animation_by_name.find(name); it != animation_by_name.end()) return it->second;
    return -1;
}

std::vector<std::string> Resolved::animation_names() const {
    std::vector<std::string> out;
    out.reserve(animation_by_name.size());
    for (const auto& [n, i] : animation_by_name) out.push_back(n);
    return out;
}

Resolved resolve(const model::Document& doc) {
    Resolved out;
    const model::Animdef& root = doc.animdef;

    // Top-level animations in document order, wherever they sit.
    struct Top {
        const Animation* a;
        const model::TargetObject* enclosing;
    };
    std::vector<Top> tops;
    for (const Animation& a : root.animations) tops.push_back({&a, nullptr});
    for (const model::TargetObject& t : root.target_objects) {
        for (const Animation& a : t.animations) tops.push_back({&a, &t});
    }
    std::stable_sort(tops.begin(), tops.end(), [](const Top& x, const Top& y) { return x.a->at < y.a->at; });

    Resolver r(out);
    for (const Top& t : tops) r.add(*t.a, -1, t.enclosing);

    for (std::size_t i = 0; i < out.animations.size(); ++i) {
        ResolvedAnimation& a = out.animations[i];
        if (a.is_instance()) a.instance_of = out.find_animation(a.node->instance_of.text, a.parent);
    }
    for (const model::TargetObject& t : root.target_objects) {
        if (t.name.present && !t.name.text.empty()) out.target_objects.emplace(t.name.text, &t);
    }
    for (const model::Sensor& s : root.sensors) {
        if (s.name.present && !s.name.text.empty()) out.sensors.emplace(s.name.text, &s);
    }
    return out;
}

}  // namespace hsfanim::check
