// Fuzz target, structure-aware (reliability.md §7 C.1): the bytes choose a
// valid document (roundtrip_generate.h: timelines, position, scale and
// quaternion interpolators with linear, discrete, TCB and spline keys, n or
// 2 n keys per timeline, nesting, targets by path or TargetObject), which is
// written as XML (roundtrip_xml.h), linted and compiled in memory through
// the public APIs (model::load, check::check, lower::lower, exact or
// quantized as the first byte says), opened in runtime-min and played
// (Player::advance_ticks forward through every sample, then Player::seek
// backwards to the end and to one fuzzer-chosen sample of each animation,
// all animations compared at each seek). Invariants,
// each a trap:
//   - the document lints without errors and lowers (it is valid by construction);
//   - the binary opens, and every target the model names is in it;
//   - at every key tick, at a fuzzer-chosen fraction (an input byte / 256:
//     128 is half-way) of every segment in which the model fixes the value
//     of a track (one fraction per segment for the tracks of an animation
//     with as many keys), and after the end, each channel's state equals
//     what the model fixes (roundtrip_model.h: keys, linear and SLERP
//     segments, discrete holds) within float tolerance (plus the
//     quantization bound), and channels no animation drives keep their
//     defaults.
// Each animation is compared at its own samples (and all after the end);
// nested animations only while every ancestor still runs.
// FUZZ_ROUNDTRIP_PRINT=1 in the environment prints each input's document.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_check.h"
#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/diag/render.h"
#include "hsfanim/lower/lower.h"
#include "hsfanim/model/load.h"
#include "hsfanim/rt/player.h"
#include "hsfanim/rt/program.h"
#include "roundtrip_generate.h"
#include "roundtrip_model.h"
#include "roundtrip_xml.h"

namespace {

namespace rt = hsfanim::rt;
namespace rtp = hsfanim::fuzz::roundtrip;

struct Sampled {
    const rtp::Animation* animation;
    double until;              // compared at ticks <= until: the end of its ancestors
    std::uint32_t target = 0;  // the Program's target it drives
};

void flatten(const rtp::Animation& a, double until, std::vector<Sampled>& out) {
    double end = 0;
    for (const rtp::Track& t : a.tracks) end = std::max(end, rtp::track_end(a, t));
    out.push_back({&a, until, 0});
    for (const rtp::Animation& child : a.children) flatten(child, std::min(until, end), out);
}

[[noreturn]] void mismatch(const std::string& xml, const rtp::Animation& a, const rtp::Track& t, double tick,
                           const double* want, const double* got) {
    std::fprintf(stderr,
                 "fuzz_roundtrip: %s, channel %d at tick %g: expected [%g %g %g %g], the runtime has [%g %g %g "
                 "%g]\n--- document:\n%s",
                 a.name.c_str(), static_cast<int>(t.channel), tick, want[0], want[1], want[2], want[3], got[0],
                 got[1], got[2], got[3], xml.c_str());
    hsfanim::fuzz::broken("sampled value differs from the model", __FILE__, __LINE__);
}

// Position and scale: within 1e-4 of the magnitude, plus the quantization bound.
bool close3(const double* want, const double* got, double bound) {
    for (int i = 0; i < 3; ++i)
        if (!(std::fabs(want[i] - got[i]) <= 1e-4 * (1 + std::fabs(want[i])) + bound)) return false;
    return true;
}

// Rotation: the angle between the two (q and -q are the same rotation), of
// the normalised quaternions: keys written as floats are unit only to about
// 1e-7, which acos near 1 turns into hundredths of a degree.
bool close_rotation(const double* want, const double* got, double bound_degrees) {
    double dot = 0, ww = 0, gg = 0;
    for (int i = 0; i < 4; ++i) {
        dot += want[i] * got[i];
        ww += want[i] * want[i];
        gg += got[i] * got[i];
    }
    const double c = std::min(1.0, std::fabs(dot) / std::sqrt(ww * gg));
    const double angle = 2 * std::acos(c) * 180 / 3.14159265358979323846;
    return angle <= 0.05 + bound_degrees;
}

void compare(const std::string& xml, const rtp::Animation& a, const rt::TargetState& s, double tick,
             double bound) {
    bool driven[3] = {false, false, false};
    for (const rtp::Track& t : a.tracks) {
        driven[static_cast<int>(t.channel)] = true;
        const auto want = rtp::expected(a, t, tick);
        if (!want) continue;
        double got[4] = {0, 0, 0, 0};
        bool ok = false;
        if (t.channel == rtp::Channel::rotation) {
            got[0] = s.rotation.x, got[1] = s.rotation.y, got[2] = s.rotation.z, got[3] = s.rotation.w;
            ok = close_rotation(want->v, got, bound);
        } else {
            const rt::Vec3& v = t.channel == rtp::Channel::position ? s.translation : s.scale;
            got[0] = v.x, got[1] = v.y, got[2] = v.z;
            ok = close3(want->v, got, bound);
        }
        if (!ok) mismatch(xml, a, t, tick, want->v, got);
    }
    const double identity[4] = {0, 0, 0, 1}, zero[3] = {0, 0, 0}, one[3] = {1, 1, 1};
    const double translation[3] = {s.translation.x, s.translation.y, s.translation.z};
    const double scale[3] = {s.scale.x, s.scale.y, s.scale.z};
    const double rotation[4] = {s.rotation.x, s.rotation.y, s.rotation.z, s.rotation.w};
    HSFANIM_FUZZ_CHECK(driven[0] || close3(zero, translation, 0));
    HSFANIM_FUZZ_CHECK(driven[1] || close3(one, scale, 0));
    HSFANIM_FUZZ_CHECK(driven[2] || close_rotation(identity, rotation, 0));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    // The first byte: exact keys, or quantized within one of three bounds.
    static const double bounds[] = {0, 0, 0.001, 0.01, 0.1};
    const double bound = bounds[data[0] % 5];
    // FUZZ_ROUNDTRIP_ANIMATIONS=8: documents of up to 8 animations, not 4
    // (roundtrip_generate.h), for tests/fuzz/speed's inputs of other targets.
    static const std::size_t most = [] {
        const char* n = std::getenv("FUZZ_ROUNDTRIP_ANIMATIONS");
        return n != nullptr && std::atoi(n) > 0 ? static_cast<std::size_t>(std::atoi(n)) : rtp::kMaxAnimations;
    }();
    const rtp::Document doc = rtp::generate(data + 1, size - 1, most);
    const std::string xml = rtp::write_xml(doc);
    // To see what an input stands for: FUZZ_ROUNDTRIP_PRINT=1 fuzz_roundtrip INPUT
    static const bool print = std::getenv("FUZZ_ROUNDTRIP_PRINT") != nullptr;
    if (print) std::fputs(xml.c_str(), stdout);

    hsfanim::diag::DiagnosticSink sink;
    const auto model = hsfanim::model::load(xml, "roundtrip.xml", hsfanim::model::LoadOptions{}, sink);
    if (model) (void)hsfanim::check::check(*model, hsfanim::check::CheckOptions{}, sink);
    if (!model || sink.has_errors()) {
        std::ostringstream text;
        for (const hsfanim::diag::Diagnostic& d : sink.diagnostics())
            hsfanim::diag::render_text(text, d, {.color = false, .show_source = false});
        std::fprintf(stderr, "fuzz_roundtrip: a generated document does not lint:\n%s--- diagnostics:\n%s",
                     xml.c_str(), text.str().c_str());
        hsfanim::fuzz::broken("a generated document lints", __FILE__, __LINE__);
    }
    hsfanim::lower::LowerOptions options;
    if (bound > 0) {
        options.quantize.enabled = true;
        options.quantize.max_error = bound;
    }
    const auto binary = hsfanim::lower::lower(*model, hsfanim::check::resolve(*model), options, sink);
    HSFANIM_FUZZ_CHECK(binary.has_value());
    rt::Error error;
    const auto program = rt::Program::open(binary->data(), binary->size(), &error);
    if (!program) std::fprintf(stderr, "fuzz_roundtrip: the runtime refuses the binary: %s\n", error.message);
    HSFANIM_FUZZ_CHECK(program.has_value());

    // The Program's target of each document target, looked up once (not per sample).
    std::map<std::string, std::uint32_t, std::less<>> index;  // target path -> the Program's target
    for (std::uint32_t t = 0; t < program->target_count(); ++t) {
        char path[256];
        const std::size_t n = program->target_path(t, path, sizeof path);
        index.emplace(std::string(path, std::min(n, sizeof path - 1)), t);
    }
    std::vector<Sampled> animations;
    for (const rtp::Animation& a : doc.animations) flatten(a, 1e300, animations);
    for (Sampled& s : animations) {
        const auto it = index.find(doc.targets[s.animation->target]);
        HSFANIM_FUZZ_CHECK(it != index.end());
        s.target = it->second;
    }

    // The samples: each animation at its own key ticks, at one chosen
    // fraction of each of its segments (the next input byte / 256, so the
    // half-way point too), and every animation after the end of all. An
    // animation is compared at its own samples only: comparing every one at
    // every other's ticks made the work grow with the square of the document
    // and sampled nothing the format fixes more often.
    //   The tracks of one animation with as many keys (n or 2 n) share their
    // segments, and they share the fraction too: one step compares them all.
    // Each channel's segment value comes from its own two keys and its own
    // kind (roundtrip_model.h), so a fraction of its own would check the same
    // formula at another point of the same segment, nothing a shared one
    // cannot catch; the fractions still differ from segment to segment and
    // input to input. A fraction sample where none of those tracks has a
    // value the model fixes (every one of them in a t or b segment there, or
    // a half-turn SLERP) compares nothing of them, so it is not played: 37 %
    // of the shared ones (the 60 inputs of tests/fuzz/speed), which leaves
    // half the fraction samples of one per track. Key ticks are all kept:
    // each one is the only check of its key's value (and of its
    // quantization), and of the lookup at the boundary of two segments.
    struct Sample {
        double tick;
        std::size_t animation;  // into `animations`; all of them: kAll
        bool operator<(const Sample& o) const { return tick < o.tick || (tick == o.tick && animation < o.animation); }
        bool operator==(const Sample& o) const { return tick == o.tick && animation == o.animation; }
    };
    constexpr std::size_t kAll = ~std::size_t{0};
    std::vector<Sample> samples;
    double last = 0;
    std::size_t choice = 0;
    for (std::size_t i = 0; i < animations.size(); ++i) {
        const rtp::Animation& a = *animations[i].animation;
        for (std::size_t first = 0; first < a.tracks.size(); ++first) {
            const std::size_t m = a.tracks[first].keys.size();
            bool seen = false;  // an earlier track with m keys did these ticks
            for (std::size_t t = 0; t < first; ++t) seen = seen || a.tracks[t].keys.size() == m;
            if (seen) continue;
            for (std::size_t j = 0; j < m; ++j) {
                const double at = rtp::key_tick(a.timeline, m, j);
                samples.push_back({at, i});
                last = std::max(last, at);
                if (j + 1 == m) continue;
                const double next = rtp::key_tick(a.timeline, m, j + 1);
                const double tick = at + data[choice++ % size] / 256.0 * (next - at);
                bool fixed = false;
                for (std::size_t t = first; t < a.tracks.size() && !fixed; ++t)
                    fixed = a.tracks[t].keys.size() == m && rtp::expected(a, a.tracks[t], tick).has_value();
                if (fixed) samples.push_back({tick, i});
            }
        }
    }
    samples.push_back({last + 7, kAll});
    std::sort(samples.begin(), samples.end());
    samples.erase(std::unique(samples.begin(), samples.end()), samples.end());

    // Forward playback from tick 0 through every sample (what a viewer does,
    // O(1) per channel and step), then seeks (restart and replay, O(log keys)).
    auto player = rt::Player::create(*program);
    HSFANIM_FUZZ_CHECK(player.has_value());
    const auto check_one = [&](const Sampled& s, double tick) {
        if (tick > s.until) return;
        compare(xml, *s.animation, player->target(s.target), tick, bound);
    };
    // The samples [first, end) share one tick.
    const auto check_at = [&](std::size_t first, std::size_t end) {
        for (std::size_t k = first; k < end; ++k) {
            if (samples[k].animation != kAll) {
                check_one(animations[samples[k].animation], samples[k].tick);
                continue;
            }
            for (const Sampled& s : animations) check_one(s, samples[k].tick);
        }
    };
    const auto same_tick_end = [&](std::size_t first) {
        std::size_t end = first + 1;
        while (end < samples.size() && samples[end].tick == samples[first].tick) ++end;
        return end;
    };
    double at = 0;
    for (std::size_t k = 0; k < samples.size();) {
        const std::size_t end = same_tick_end(k);
        player->advance_ticks(samples[k].tick - at);
        at = samples[k].tick;
        check_at(k, end);
        k = end;
    }
    // Then seeks backwards: to the end, and to one fuzzer-chosen sample of
    // each animation, from the latest of those ticks to the earliest, every
    // animation compared at each (one seek restarts and replays all of them,
    // so comparing them all costs little more than comparing one; seeking to
    // every sample cost as much as the rest of the input together).
    std::vector<double> seeks = {samples.back().tick};
    for (std::size_t i = 0; i < animations.size(); ++i) {
        std::size_t own = 0;
        for (const Sample& s : samples) own += s.animation == i ? 1 : 0;
        if (own == 0) continue;
        std::size_t pick = data[choice++ % size] % own;
        for (const Sample& s : samples) {
            if (s.animation != i) continue;
            if (pick == 0) {
                seeks.push_back(s.tick);
                break;
            }
            --pick;
        }
    }
    std::sort(seeks.begin(), seeks.end(), std::greater<>());
    seeks.erase(std::unique(seeks.begin(), seeks.end()), seeks.end());
    for (const double tick : seeks) {
        player->seek(tick);
        for (const Sampled& s : animations) check_one(s, tick);
    }
    return 0;
}
