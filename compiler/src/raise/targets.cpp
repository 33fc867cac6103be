// Lowering's target table (compiler/src/lower/targets.h): every TargetObject,
// in document order, then every descriptor named elsewhere that is not yet
// known, in order of first reference, deduplicated by what it compiles to.
// A target needs a TargetObject element when it carries what only one can
// (a name, pivot, rotation, scale, collision flag, sub-targets) or has no
// path; those must lead the table. After them, any target may be written
// either way, so the fewest TargetObjects are used that leave the rest in
// first-reference order: the longest tail of the table whose targets are all
// referenced, each first referenced after the one before it.
#include "targets.h"

#include <array>
#include <limits>
#include <map>
#include <set>
#include <string_view>
#include <tuple>

#include "hsfanim/model/item_parser.h"
#include "text.h"
#include "vectors.h"

namespace hsfanim::raise {
namespace {

// A camera role's word as an SPATH writes it: the role's name in capitals
// (POSITION, TARGETFREE, ...; reference §7.2).
std::string camera_word(fb::CameraRole role) {
    return upper(fb::EnumNameCameraRole(role));
}

// Whether lowering would read `last`, the final component of an SPATH, as a
// camera role: one of the roles' words, or the specification's CAMERAPOS and
// CAMERATARGET, which it also accepts.
bool is_camera_word(std::string_view last) {
    for (const fb::CameraRole role : fb::EnumValuesCameraRole()) {
        if (role != fb::CameraRole::None && last == camera_word(role)) return true;
    }
    return last == "CAMERAPOS" || last == "CAMERATARGET";
}

std::string str(const flatbuffers::String* s) {
    return s == nullptr ? std::string() : s->str();
}

// The descriptor text of target `i` ("SPATH:...", "TID:5"), or fails.
bool path_of(const fb::Target& t, std::size_t i, std::string& out, Why& why) {
    const std::string what = "target " + std::to_string(i);
    const std::string d = str(t.descriptor());
    if (t.kind() == fb::TargetKind::None) {
        if (!d.empty() || t.id() != 0 || t.camera() != fb::CameraRole::None) {
            return why.fail(what + " has no kind but a descriptor, id or camera role");
        }
        out.clear();
        return true;
    }
    if (const char* bad = unwritable(d, false))
        return why.fail(what + "'s descriptor cannot be written: " + bad);
    if (trim(d) != d) return why.fail(what + "'s descriptor has blanks around it, which the compiler trims");
    if (t.kind() != fb::TargetKind::Spath) {
        if (t.camera() != fb::CameraRole::None)
            return why.fail(what + " has a camera role but is not an SPATH");
        const auto id = model::parse_integer(d);
        if (!id || *id != t.id()) return why.fail(what + "'s id is not the integer its descriptor says");
        out = (t.kind() == fb::TargetKind::Tid ? "TID:" : "HKEY:") + d;
        return true;
    }
    if (t.id() != 0) return why.fail(what + " is an SPATH with an id");
    const std::size_t slash = d.rfind('/');
    const std::string_view last =
        slash == std::string::npos ? std::string_view(d) : std::string_view(d).substr(slash + 1);
    if (t.camera() == fb::CameraRole::None) {
        if (d.empty()) return why.fail(what + " is an SPATH without a path");
        if (is_camera_word(last)) {
            return why.fail(what + "'s path ends in the camera word '" + std::string(last) +
                            "' but has no camera role");
        }
        out = "SPATH:" + d;
        return true;
    }
    out = "SPATH:" + d + (d.empty() ? "" : "/") + camera_word(t.camera());
    return true;
}

bool needs_object(const fb::Target& t) {
    return t.kind() == fb::TargetKind::None || (t.name() != nullptr && t.name()->size() != 0) ||
           t.pivot() != nullptr || t.rotation() != nullptr || t.scale() != nullptr || t.collision() ||
           (t.sub_targets() != nullptr && t.sub_targets()->size() != 0);
}

}  // namespace

bool plan_targets(const fb::Document& doc, const std::vector<std::int32_t>& uses, TargetPlan& out, Why& why) {
    const auto* targets = doc.targets();
    const std::size_t n = len(targets);
    out = TargetPlan{};
    out.paths.resize(n);
    out.references.resize(n);
    std::vector<std::string> descriptors(n);
    // The first target of each compiled descriptor; a later one with the same
    // can only be a TargetObject whose Path is an alias (TOB:) of another.
    std::map<std::tuple<fb::TargetKind, fb::CameraRole, std::string>, std::size_t> first_of;
    std::vector<std::size_t> same_as(n, n);
    std::size_t objects = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const fb::Target& t = *at(targets, i);
        if (!path_of(t, i, descriptors[i], why)) return false;
        if (t.kind() != fb::TargetKind::None) {
            const auto [it, fresh] = first_of.try_emplace({t.kind(), t.camera(), str(t.descriptor())}, i);
            if (!fresh) same_as[i] = it->second;
        }
        if (needs_object(t) || same_as[i] != n) objects = i + 1;
    }

    constexpr std::size_t unused = std::numeric_limits<std::size_t>::max();
    std::vector<std::size_t> first_use(n, unused);
    for (std::size_t k = 0; k < uses.size(); ++k) {
        const auto t = static_cast<std::size_t>(uses[k]);
        if (first_use[t] == unused) first_use[t] = k;
    }
    std::size_t tail = n;
    while (tail > 0 && first_use[tail - 1] != unused &&
           (tail == n || first_use[tail - 1] < first_use[tail])) {
        --tail;
    }
    out.objects = std::max(objects, tail);

    // TOB:name resolves (trimmed) to the first TargetObject of that name.
    std::set<std::string, std::less<>> names;
    std::vector<char> named(n, 0);
    for (std::size_t i = 0; i < out.objects; ++i) {
        const std::string name = str(at(targets, i)->name());
        named[i] = !name.empty() && trim(name) == name && names.insert(name).second ? 1 : 0;
    }
    // Of TargetObjects sharing a descriptor, the first named one writes it
    // as its Path and the others alias it, so that all compile to it; a
    // descriptor written anywhere names the first of them, as in the table.
    std::vector<std::size_t> leader(n, n);
    for (std::size_t i = 0; i < out.objects; ++i) {
        if (same_as[i] == n) {
            leader[i] = i;
        } else if (named[i] != 0 && named[leader[same_as[i]]] == 0) {
            leader[same_as[i]] = i;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::string name = str(at(targets, i)->name());
        const std::size_t first = same_as[i] == n ? i : same_as[i];
        out.paths[i] = descriptors[i];
        if (i >= out.objects) {
            out.references[i] = descriptors[i];
            continue;
        }
        const std::size_t lead = leader[first];
        if (lead != i && named[lead] == 0) {
            return why.fail("targets " + std::to_string(first) + " and " + std::to_string(i) +
                            " are TargetObjects of one path, '" + descriptors[i] +
                            "', and XML can write the second only as an alias of a named one");
        }
        if (lead != i) out.paths[i] = "TOB:" + str(at(targets, lead)->name());
        if (named[i] != 0) {
            out.references[i] = "TOB:" + name;
        } else if (first == i) {
            out.references[i] = descriptors[i];  // the descriptor resolves to the first
        }
    }
    return true;
}

}  // namespace hsfanim::raise
