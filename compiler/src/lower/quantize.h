// Quantizing keys: the lossy pass of `hsfanim compile --quantize`, between
// making the plan and emitting it. The encoding is schema/hsfanim.fbs's
// "Quantized keys"; the options, the error metric and the report are
// lower.h's. Internal to hsfanim::lower.
#pragma once

#include <vector>

#include "hsfanim/lower/lower.h"
#include "plan.h"

namespace hsfanim::lower {

/// Quantizes the eligible interpolators of `plan` in place (quant_bits ..
/// quant_keys are set; `values` stay, as the exact fallback, and emit writes
/// one or the other) where `options` allow it, and appends a
/// TrackReport for every eligible interpolator, in interpolator order, to
/// `tracks`. Each candidate encoding is decoded, key by key, with
/// runtime-min's decoder (rt::KeyReader) to measure its error.
/// Deterministic: the same plan and options give the same result.
void quantize(Plan& plan, const QuantizeOptions& options, std::vector<TrackReport>& tracks);

}  // namespace hsfanim::lower
