// Emitting: a plan into FlatBuffers bytes. The only code of the project that
// uses FlatBufferBuilder.
//
// Determinism: objects are created in one fixed order (root strings, then
// strings, targets, timelines, interpolators, animations, sensors, each in
// plan order, children before their table); every string goes through
// CreateSharedString, whose pool compares contents, so equal strings share
// storage the same way on every run; defaults are not written
// (ForceDefaults(false)) and neither are empty vectors or empty strings;
// padding is zeroed by the builder. The integrity trailer
// (runtime-min/include/hsfanim/rt/integrity.h) is appended last. The format
// minor is the lowest that the file's features need: 1.0 when every key is a
// float or a string (byte for byte what a 1.0 writer makes), 1.1 with
// quantized keys, 1.2 with decimal keys or packed ticks.
#include <string>
#include <vector>

#include "hsfanim/lower/lower.h"
#include "hsfanim/rt/integrity.h"
#include "plan.h"

namespace hsfanim::lower {
namespace {

namespace fbs = flatbuffers;

class Emitter {
public:
    Emitter() : fbb_(4096) { fbb_.ForceDefaults(false); }

    std::vector<std::uint8_t> run(const Plan& plan, SectionSizes& sizes) {
        // Each section's bytes are what the builder grew by while writing it
        // (it writes back to front, so growth is exactly what was added).
        const auto section = [&](std::size_t& into, auto&& make) {
            const std::size_t before = fbb_.GetSize();
            auto made = make();
            into += fbb_.GetSize() - before;
            return made;
        };
        std::size_t interpolator_bytes = 0;
        const auto name = section(sizes.strings, [&] { return str(plan.name); });
        const auto version = section(sizes.strings, [&] { return str(plan.version); });
        const auto vendor = section(sizes.strings, [&] { return str(plan.vendor); });
        const auto file = section(sizes.strings, [&] { return str(plan.file); });
        const auto strings = section(sizes.strings, [&] { return strings_vector(plan.strings); });
        const auto targets = section(sizes.targets, [&] {
            return tables(plan.targets, [&](const PlanTarget& t) { return target(t); });
        });
        const auto timelines = section(sizes.timelines, [&] {
            return tables(plan.timelines, [&](const PlanTimeline& t) { return timeline(t); });
        });
        const auto interpolators = section(interpolator_bytes, [&] {
            return tables(plan.interpolators,
                          [&](const PlanInterpolator& i) { return interpolator(i, sizes); });
        });
        // Key vectors were counted apart while the interpolators were written.
        sizes.interpolators += interpolator_bytes - sizes.keys_exact - sizes.keys_decimal - sizes.keys_quantized;
        const auto animations = section(sizes.animations, [&] {
            return tables(plan.animations, [&](const PlanAnimation& a) { return animation(a); });
        });
        const auto sensors = section(sizes.sensors, [&] {
            return tables(plan.sensors, [&](const PlanSensor& s) { return sensor(s); });
        });
        const std::size_t body = fbb_.GetSize();

        const fb::FormatVersion format(format_major, format_minor_of(plan));
        fb::DocumentBuilder b(fbb_);
        b.add_format_version(&format);
        b.add_name(name);
        b.add_version(version);
        b.add_vendor(vendor);
        b.add_ticks_per_second(plan.ticks_per_second);
        b.add_delay(plan.delay);
        b.add_file(file);
        b.add_strings(strings);
        b.add_targets(targets);
        b.add_timelines(timelines);
        b.add_interpolators(interpolators);
        b.add_animations(animations);
        b.add_sensors(sensors);
        fb::FinishDocumentBuffer(fbb_, b.Finish());
        sizes.header = fbb_.GetSize() - body;
        sizes.trailer = rt::trailer_size;
        const std::uint8_t* data = fbb_.GetBufferPointer();
        std::vector<std::uint8_t> out(data, data + fbb_.GetSize());
        out.resize(out.size() + rt::trailer_size);
        rt::write_trailer(out.data(), fbb_.GetSize(), out.data() + fbb_.GetSize());
        return out;
    }

private:
    // An absent string reads as empty; an empty one is not written.
    fbs::Offset<fbs::String> str(const std::string& s) { return s.empty() ? 0 : fbb_.CreateSharedString(s); }

    template <class T>
    fbs::Offset<fbs::Vector<T>> scalars(const std::vector<T>& v) {
        return v.empty() ? 0 : fbb_.CreateVector(v);
    }

    template <class T>
    fbs::Offset<fbs::Vector<const T*>> structs(const std::vector<T>& v) {
        return v.empty() ? 0 : fbb_.CreateVectorOfStructs(v);
    }

    fbs::Offset<fbs::Vector<fbs::Offset<fbs::String>>> strings_vector(const std::vector<std::string>& v) {
        if (v.empty()) return 0;
        std::vector<fbs::Offset<fbs::String>> offsets;
        offsets.reserve(v.size());
        // Not str(): an empty string in the table is a value (an AttSwitch key
        // meaning "no style"), so it is written.
        for (const std::string& s : v) offsets.push_back(fbb_.CreateSharedString(s));
        return fbb_.CreateVector(offsets);
    }

    template <class T, class F>
    auto tables(const std::vector<T>& items, F&& make) -> fbs::Offset<fbs::Vector<decltype(make(items[0]))>> {
        if (items.empty()) return 0;
        std::vector<decltype(make(items[0]))> offsets;
        offsets.reserve(items.size());
        for (const T& item : items) offsets.push_back(make(item));
        return fbb_.CreateVector(offsets);
    }

    fbs::Offset<fb::Target> target(const PlanTarget& t) {
        const auto descriptor = str(t.descriptor);
        const auto name = str(t.name);
        const auto subs = tables(t.sub_targets, [&](const PlanSubTarget& s) {
            const auto sname = str(s.name);
            const auto indices = scalars(s.indices);
            return fb::CreateSubTarget(fbb_, sname, s.type, indices);
        });
        return fb::CreateTarget(fbb_, t.kind, descriptor, t.id, t.camera, name, t.pivot ? &*t.pivot : nullptr,
                                t.rotation ? &*t.rotation : nullptr, t.scale ? &*t.scale : nullptr,
                                t.collision, subs);
    }

    fbs::Offset<fb::Timeline> timeline(const PlanTimeline& t) {
        // `ticks` is required: written even if empty (it is when packed).
        const auto ticks = fbb_.CreateVector(t.packed() ? std::vector<std::uint32_t>{} : t.ticks);
        const auto modifiers = structs(t.mods.modifiers);
        const auto tcb = structs(t.mods.tcb);
        const auto tick_keys = scalars(t.tick_keys);
        const auto count = t.packed() ? static_cast<std::uint32_t>(t.ticks.size()) : 0U;
        return fb::CreateTimeline(fbb_, ticks, modifiers, tcb, count, t.tick_base, t.tick_bits, tick_keys);
    }

    fbs::Offset<fb::Interpolator> interpolator(const PlanInterpolator& i, SectionSizes& sizes) {
        const auto name = str(i.name);
        // The quantized keys, else the decimal keys, else the floats (plan.h).
        const bool quantized = i.quantized();
        const bool decimal = i.decimal();
        std::size_t before = fbb_.GetSize();
        const auto values = quantized || decimal ? 0 : scalars(i.values);
        sizes.keys_exact += fbb_.GetSize() - before;
        before = fbb_.GetSize();
        const auto dec_base = decimal ? scalars(i.dec_base) : 0;
        const auto dec_bits = decimal ? scalars(i.dec_bits) : 0;
        const auto dec_keys = decimal ? scalars(i.dec_keys) : 0;
        // dec_digits is a table field: counted with the rest of the table.
        sizes.keys_decimal += fbb_.GetSize() - before;
        before = fbb_.GetSize();
        const auto quant_min = quantized ? scalars(i.quant_min) : 0;
        const auto quant_step = quantized ? scalars(i.quant_step) : 0;
        const auto quant_keys = quantized ? scalars(i.quant_keys) : 0;
        sizes.keys_quantized += fbb_.GetSize() - before;
        const auto strings = scalars(i.strings);
        const auto modifiers = structs(i.mods.modifiers);
        const auto tcb = structs(i.mods.tcb);
        const auto spins = scalars(i.mods.spins);
        fbs::Offset<fbs::Vector<fbs::Offset<fbs::String>>> geom_types = 0;
        if (!i.geom_types.empty()) {
            std::vector<fbs::Offset<fbs::String>> offsets;
            for (const std::string& g : i.geom_types) offsets.push_back(fbb_.CreateSharedString(g));
            geom_types = fbb_.CreateVector(offsets);
        }
        const auto trail_color = str(i.trail_color);
        const auto trail_style = str(i.trail_style);
        return fb::CreateInterpolator(fbb_, i.kind, name, i.key_count, i.keys_per_tick, values, strings,
                                      modifiers, tcb, spins, i.axis ? &*i.axis : nullptr, i.follow_path,
                                      i.direction ? &*i.direction : nullptr, i.color_component, geom_types,
                                      i.trail_type, trail_color, i.trail_weight, trail_style, i.use_findex,
                                      i.quant_bits, quant_min, quant_step, quant_keys,
                                      decimal ? i.dec_digits : std::uint8_t{0}, dec_base, dec_bits, dec_keys);
    }

    fbs::Offset<fb::Animation> animation(const PlanAnimation& a) {
        const auto name = str(a.name);
        return fb::CreateAnimation(fbb_, name, a.parent, a.child_count, a.descendant_count, a.target,
                                   a.timeline, a.first_interpolator, a.interpolator_count, a.instance_of,
                                   a.loop, a.rloop, a.delay, a.active, a.current_tick, a.accel_time,
                                   a.decel_time);
    }

    fbs::Offset<fb::Sensor> sensor(const PlanSensor& s) {
        const auto conditions = tables(s.conditions, [&](const PlanCondition& c) {
            const auto value = str(c.value);
            return fb::CreateCondition(fbb_, c.event, c.target.kind, c.target.index, value, c.invert,
                                       c.idle_only);
        });
        const auto actions = tables(s.actions, [&](const PlanAction& a) {
            const auto type_name = str(a.type_name);
            const auto target_text = str(a.target_text);
            const auto value = str(a.value);
            return fb::CreateAction(fbb_, a.type, type_name, a.target.kind, a.target.index, target_text,
                                    value, a.value_delay, a.delay);
        });
        return fb::CreateSensor(fbb_, s.active, s.delay, conditions, actions);
    }

    fbs::FlatBufferBuilder fbb_;
};

}  // namespace

std::vector<std::uint8_t> emit(const Plan& plan, SectionSizes* sizes) {
    SectionSizes counted;
    std::vector<std::uint8_t> out = Emitter().run(plan, counted);
    if (sizes != nullptr) *sizes = counted;
    return out;
}

}  // namespace hsfanim::lower
