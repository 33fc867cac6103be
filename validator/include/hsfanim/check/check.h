// The semantic checks: every rule the format has beyond its XSD.
//
// Rules, by family (source file in validator/src/check/), with their codes:
//
//  structure  (rules_structure.cpp)
//   S1 the root is Animdef or BehaviorManager ............... ROOT_ELEMENT
//   S2 known elements only where they mean something ........ ELEMENT_PLACEMENT
//   S3 unknown elements and attributes, "did you mean" ...... UNKNOWN_ELEMENT, UNKNOWN_ATTRIBUTE
//   S4 SView-dialect elements ............................... FOREIGN_ELEMENT
//   (text in containers and elements in lists: the XSD's SCHEMA_INVALID)
//  timing     (rules_timing.cpp)
//   T1 exactly one Timeline per Animation (not for instances,
//      nor for pure groups: children and no interpolators) . TIMELINE_MISSING, TIMELINE_DUPLICATE
//   T2 ticks: present, integer, >= 0, < 2^31, increasing ..... TIMELINE_EMPTY, TICK_NEGATIVE,
//                                                              TICK_RANGE, TICK_NOT_INCREASING
//   T3 keys against ticks (DECISIONS §4) .................... KEYS_NOT_MULTIPLE, TIMELINE_UNUSED,
//                                                              KEYS_PAST_END, INTERPOLATOR_EMPTY
//  keys       (rules_keys.cpp)
//   K1 arity per interpolator ............................... KEY_ARITY, KEY_STRING_EXPECTED
//   K2 quaternions unit, colours in 0..1, matrices affine ... KEY_QUAT_NOT_UNIT, KEY_QUAT_ZERO,
//                                                              KEY_COLOR_RANGE, KEY_MATRIX_NOT_AFFINE
//   K3 modifiers that apply to the interpolator ............. MODIFIER_NOT_APPLICABLE
//   K4 instance keys, axis and direction; Trail Weight
//      fits 32 bits ......................................... KEY_INSTANCE_FIELDS, AXIS_ZERO,
//                                                              DIRECTION_ZERO, NUMBER_INVALID
//  animations (rules_animations.cpp)
//   A1 interpolators have a target after inheritance ........ ANIMATION_NO_TARGET
//   A2 looping animations have length > 0 ................... LOOP_ZERO_LENGTH
//   A3 times and counts not negative, times < 2^31,
//      Loop < 2^32 .......................................... TIME_NEGATIVE, TICK_RANGE,
//                                                              NUMBER_INVALID
//   A4 AccelTime + DecelTime fit ............................ ACCEL_DECEL_TOO_LONG
//   A5 TicksPerSecond > 0 and < 2^32; CurrentTick within
//      the timeline ......................................... TICKS_PER_SECOND, NUMBER_INVALID,
//                                                              CURRENT_TICK_RANGE
//  references (rules_references.cpp)
//   R1 target descriptors have a known prefix ............... TARGET_PREFIX, TARGET_EMPTY,
//                                                              TARGET_NOT_INTEGER
//   R2 TOB:, ANIM:, SSR: resolve (hierarchically) ........... TOB_UNRESOLVED, ANIM_UNRESOLVED,
//                                                              SSR_UNRESOLVED
//   R3 names unique (animations by hierarchical name, so every
//      ANIM:/InstanceOf reference is unambiguous); one alias
//      per path ............................................. NAME_DUPLICATE, TARGET_OBJECT_DUPLICATE
//   R4 animation targets are objects ........................ TARGET_KIND
//   R5 SubTarget indices in 0..2^32-1 ....................... NUMBER_INVALID
//  instancing (rules_instancing.cpp)
//   I1 InstanceOf resolves, no chains, no cycles ............ INSTANCE_UNRESOLVED, INSTANCE_CHAIN,
//                                                              INSTANCE_CYCLE
//   I2 what instancing ignores .............................. INSTANCE_NO_EFFECT
//  sensors    (rules_sensors.cpp)
//   E1 known events (aliases noted) ......................... EVENT_UNKNOWN, EVENT_ALIAS
//   E2 Invert only on level events; IdleOnly on objects ..... INVERT_ON_EDGE, IDLE_ONLY_TARGET
//   E3 action types, their target kinds and values (a
//      delay < 2^31) ........................................ ACTION_UNKNOWN, TARGET_KIND,
//                                                              VALUE_NOT_NUMBER, TICK_RANGE
//   E4 sensors that can fire ................................ SENSOR_NO_CONDITION, SENSOR_TWO_EDGES
//  limits     (rules_limits.cpp)
//   C1 at most 2^17 animations, channels (instances count
//      their source's interpolators) and segment-switch keys,
//      at most 2^20 targets, sub-targets, sensors, conditions
//      and actions: what a player holds ..................... LIMIT_COUNT
//  hoops      (rules_hoops.cpp; only with CheckOptions::hoops)
//   H1 portability: HOOPS_IGNORED, HOOPS_PLAYS_DIFFERENTLY, HOOPS_UNREADABLE
//
// The ranges (2^31, 2^32, 32-bit Weight, zero-length vectors) are those of
// hsfanim/check/limits.h, which the compiler's lowering shares: every value
// it refuses is an error here first, with the same code at the same place.
#pragma once

#include "hsfanim/diag/sink.h"
#include "hsfanim/model/document.h"

namespace hsfanim::check {

class StreamedKeys;

struct CheckOptions {
    bool hoops = false;  // also report HOOPS portability warnings
    // The key rules' findings for the interpolators whose keys were judged,
    // and dropped, while the document was read (hsfanim/check/streamed_keys.h);
    // null when every key is in the model. Not with `hoops`.
    const StreamedKeys* streamed = nullptr;
};

/// Runs every rule over `doc`, reporting to `sink`. Returns true when no
/// error-severity diagnostic was reported by the checks.
[[nodiscard]] bool check(const model::Document& doc, const CheckOptions& options,
                         diag::DiagnosticSink& sink);

}  // namespace hsfanim::check
