#include "hsfanim/lower/lower.h"

#include <algorithm>

#include "packing.h"
#include "plan.h"
#include "quantize.h"
#include "refusal.h"

namespace hsfanim::lower {
namespace {

// A quantized file that is not smaller than the exact one is not worth
// shipping (quantize.cpp decides track by track, but which vtables the
// builder shares is known only for the whole file): the exact one is
// returned then, and every track is reported as kept exact for its size.
void keep_exact_if_smaller(Plan& plan, std::vector<std::uint8_t>& out, SectionSizes& sizes,
                           std::vector<TrackReport>& tracks) {
    std::vector<std::uint8_t> bits;
    bits.reserve(plan.interpolators.size());
    for (PlanInterpolator& i : plan.interpolators) {
        bits.push_back(i.quant_bits);
        i.quant_bits = 0;
    }
    SectionSizes exact_sizes;
    std::vector<std::uint8_t> exact = emit(plan, &exact_sizes);
    if (exact.size() <= out.size()) {
        out = std::move(exact);
        sizes = exact_sizes;
        for (TrackReport& t : tracks) {
            if (t.outcome != TrackReport::Outcome::quantized) continue;
            t.outcome = TrackReport::Outcome::not_smaller;
            t.bits = 0;
            t.max_error = 0;
            t.bytes = t.exact_bytes;
        }
        return;
    }
    for (std::size_t i = 0; i < bits.size(); ++i) plan.interpolators[i].quant_bits = bits[i];
}

// Packing saves key and tick bytes but widens the Interpolator and Timeline
// vtables (one more of each shape, each up to 60 bytes, written once per
// file). Where it saves little the file is emitted without it too, and the
// smaller kept; where it saves more than every vtable could cost, not.
// A plan with nothing packed is emitted once: unpacked, it is the same plan.
void keep_unpacked_if_smaller(Plan& plan, std::vector<std::uint8_t>& out, SectionSizes& sizes) {
    constexpr std::size_t most_vtables_cost = 1024;
    if (!packed(plan) || packing_saving(plan) > most_vtables_cost) return;
    Packing packing = unpack(plan);
    SectionSizes unpacked_sizes;
    std::vector<std::uint8_t> plain = emit(plan, &unpacked_sizes);
    if (plain.size() > out.size()) {
        repack(plan, std::move(packing));
        return;
    }
    out = std::move(plain);
    sizes = unpacked_sizes;
}

}  // namespace

std::optional<std::vector<std::uint8_t>> lower(const model::Document& doc, const check::Resolved& resolved,
                                               const LowerOptions& options, diag::DiagnosticSink& sink,
                                               LowerReport* report) {
    Refusal refusal(doc, sink);
    Plan plan = make_plan(doc, resolved, refusal);
    if (refusal.refused()) return std::nullopt;
    encode_decimal(plan);
    pack_ticks(plan);
    std::vector<TrackReport> tracks;
    if (options.quantize.enabled) quantize(plan, options.quantize, tracks);
    SectionSizes sizes;
    std::vector<std::uint8_t> out = emit(plan, &sizes);
    if (options.quantize.enabled && !options.quantize.even_if_larger &&
        std::any_of(plan.interpolators.begin(), plan.interpolators.end(),
                    [](const PlanInterpolator& i) { return i.quantized(); })) {
        keep_exact_if_smaller(plan, out, sizes, tracks);
    }
    keep_unpacked_if_smaller(plan, out, sizes);
    if (report != nullptr) {
        report->format_minor = format_minor_of(plan);
        report->sections = sizes;
        report->tracks = std::move(tracks);
    }
    return out;
}

}  // namespace hsfanim::lower
