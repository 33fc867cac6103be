// From recorded playback to the panels of a chart: which channels the chosen
// animations drive on each target, their values at every sample, where
// their keyframes and cycles fell, and the event lane's annotations.
//
// One panel per target and channel kind, targets in Document order, kinds in
// the order of PanelKind below (position, rotation, scale, matrix, colour,
// segment switch, attribute switch, segment move, vertex morph, colour
// morph, trail, instance creation). Channels without a target (segment
// switches and instance creations of an animation without one) are grouped
// under "ANIM:name".
//
// Rotation is shown as Euler angles in degrees (euler_degrees): the angle
// about y (yaw), about x (pitch) and about z (roll) of R = Ry * Rx * Rz,
// column vectors (roll applied first). A turn about one of the axes shows as
// that angle alone (pitch within -90..90); yaw and roll are unwrapped over
// time, so a wheel turning -1200 degrees reads -1200, not a saw tooth.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "hsfanim/rt/maths.h"
#include "hsfanim/rt/program.h"
#include "plot/chart.h"
#include "plot/playback_trace.h"

namespace hsfanim::tool::plot {

/// Euler angles of unit quaternion `q` in degrees, as above: x (pitch), y
/// (yaw), z (roll); at pitch +-90 the roll is 0 and the yaw takes it all.
[[nodiscard]] rt::Vec3 euler_degrees(const rt::Quat& q);

/// Adds multiples of 360 to each value so that no step between neighbours
/// exceeds 180 degrees (NaN values are skipped).
void unwrap_degrees(std::vector<double>& values);

/// What to plot: the chosen animations (by index) and, optionally, one target.
struct Selection {
    std::vector<bool> animations;
    std::optional<std::uint32_t> target;
};

/// The ticks where samples must fall for exact keyframes, cycle boundaries
/// and starts: read off a first recording of the selection.
[[nodiscard]] std::vector<double> exact_ticks(const rt::Program& program, const Trace& trace,
                                              const Selection& selection);

/// The panels of `selection` over `trace`, keyframes and cycles within
/// [from, to].
[[nodiscard]] std::vector<Panel> build_panels(const rt::Program& program, const Trace& trace,
                                              const Selection& selection, double from, double to);

/// The event lane: the input events, the sensor-triggered starts (and
/// restarts) of the chosen animations and the host actions, by tick.
[[nodiscard]] std::vector<Annotation> build_annotations(const rt::Program& program, const Trace& trace,
                                                        const Selection& selection,
                                                        std::span<const InputEventAt> events);

}  // namespace hsfanim::tool::plot
