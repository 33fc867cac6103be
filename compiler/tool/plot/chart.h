// What a plot shows, in data units (ticks and channel values), before any
// geometry: the panels of every target and channel kind, their series,
// keyframes, cycles, and the annotations of the event lane. channels.h builds
// it from playback; render_svg.h draws it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace hsfanim::tool::plot {

enum class PanelKind {
    curves,  // series of numbers (position, rotation, scale, morph weights)
    steps,   // series of level indices into Panel::levels, drawn as steps
    bands,   // one colour band per series (Series::colors)
};

struct Rgb {
    double r = 0, g = 0, b = 0;
};

struct Series {
    std::string name;                // "x", "weight", "diffuse (faces)"
    std::string stroke;              // "#d62728"
    std::vector<double> values;      // one per Chart::ticks; NaN: no value there
    std::vector<Rgb> colors;         // bands: one per Chart::ticks
    std::vector<bool> set;           // bands: whether the colour was applied yet
};

/// A stretch of one animation's playback: a pass of a loop, or the backward
/// half of a ping-pong.
struct Span {
    double from = 0;
    double to = 0;
};

/// A short text on a panel at a tick ("SPATH:0 → SPATH:1" where a morph moves on).
struct Note {
    double tick = 0;
    std::string text;
};

struct Panel {
    std::string target;              // the target's path, or ANIM:name for channels without a target
    std::string channel;             // "position", "rotation", ...
    std::string unit;                // "", "degrees", "weight 0..1"
    std::string animations;          // the animations driving it: "swing"
    PanelKind kind = PanelKind::curves;
    std::vector<Series> series;
    std::vector<std::string> levels; // steps: the level names, level 0 first (drawn at the bottom)
    std::vector<double> keys;        // global ticks of keyframes
    std::vector<Span> shaded;        // alternate cycles (or backward passes)
    std::vector<double> boundaries;  // where cycles begin
    std::string shading;             // what the shaded spans are: "backward passes", "alternate cycles"
    std::string cycling;             // the animation whose cycles they are
    std::vector<Note> notes;
};

enum class AnnotationKind {
    event,   // an input event of --events
    start,   // an animation started by a sensor (or restarted)
    action,  // an action handed to the host
};

struct Annotation {
    double tick = 0;
    AnnotationKind kind = AnnotationKind::event;
    std::string text;
};

struct Chart {
    std::string title;               // "door.xml"
    std::string subtitle;            // "target TOB:door · 10 ticks per second"
    double from = 0, to = 1;         // the ticks shown
    double ticks_per_second = 10;
    std::vector<double> ticks;       // the sampled ticks, increasing
    std::vector<Panel> panels;
    std::vector<Annotation> annotations;
};

}  // namespace hsfanim::tool::plot
