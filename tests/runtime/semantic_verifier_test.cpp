// The open-time checks behind the checksum (design/reliability.md §7 B.6 and
// B.7): buffers built by hand with the FlatBuffers builder, sealed with a
// valid trailer, each breaking one rule that the verifier alone does not see
// (or, for the shared-subtable bomb, one it sees only with our limits). Each
// must be refused with its code and the rule named in the message.
//
// The schema has no unions, so reliability.md's union cases do not apply.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/rt/integrity.h"
#include "hsfanim/rt/program.h"
#include "sealed.h"

namespace rt = hsfanim::rt;
namespace fb = hsfanim::fb;

namespace {

using Builder = flatbuffers::FlatBufferBuilder;

const fb::FormatVersion v1_0(1, 0);

using test_support::sealed;

struct Refusal {
    rt::ErrorCode code = rt::ErrorCode::ok;
    std::string message;
};

Refusal open(const std::vector<std::uint8_t>& bytes) {
    rt::Error e;
    const auto p = rt::Program::open(bytes.data(), bytes.size(), &e);
    if (p) return {};
    return {e.code, e.message};
}

void check_refused(const std::vector<std::uint8_t>& bytes, rt::ErrorCode code, const std::string& rule) {
    const Refusal r = open(bytes);
    CHECK(r.code == code);
    INFO("message: " << r.message);
    CHECK(r.message.rfind(rule + ":", 0) == 0);
}

// A document of one timeline (0 10) and one Pos interpolator of two keys,
// driven by one animation; `edit` changes the pieces before they are built.
struct Parts {
    std::vector<std::uint32_t> ticks{0, 10};
    fb::InterpolatorKind kind = fb::InterpolatorKind::Pos;
    std::vector<float> values{0, 0, 0, 1, 2, 3};
    std::uint32_t key_count = 2;
    int timeline = 0;
    std::uint32_t ticks_per_second = 10;
};

std::vector<std::uint8_t> document(const Parts& p) {
    Builder b;
    auto tl = fb::CreateTimelineDirect(b, &p.ticks);
    std::vector<flatbuffers::Offset<fb::Timeline>> tls{tl};
    auto tlv = b.CreateVector(tls);
    auto values = b.CreateVector(p.values);
    fb::InterpolatorBuilder ib(b);
    ib.add_kind(p.kind);
    ib.add_key_count(p.key_count);
    ib.add_values(values);
    auto ip = ib.Finish();
    std::vector<flatbuffers::Offset<fb::Interpolator>> ips{ip};
    auto ipv = b.CreateVector(ips);
    auto target = fb::CreateTargetDirect(b, fb::TargetKind::Spath, "MODEL/door");
    std::vector<flatbuffers::Offset<fb::Target>> ts{target};
    auto tv = b.CreateVector(ts);
    fb::AnimationBuilder ab(b);
    ab.add_target(0);
    ab.add_timeline(p.timeline);
    ab.add_first_interpolator(0);
    ab.add_interpolator_count(1);
    auto anim = ab.Finish();
    std::vector<flatbuffers::Offset<fb::Animation>> as{anim};
    auto av = b.CreateVector(as);
    fb::DocumentBuilder db(b);
    db.add_format_version(&v1_0);
    db.add_ticks_per_second(p.ticks_per_second);
    db.add_targets(tv);
    db.add_timelines(tlv);
    db.add_interpolators(ipv);
    db.add_animations(av);
    b.Finish(db.Finish(), fb::DocumentIdentifier());
    return sealed(b);
}

}  // namespace

TEST_CASE("semantic verifier: the hand-built base document opens") {
    // Guards the cases below: each refusal comes from the one field it changes.
    const Refusal r = open(document(Parts{}));
    INFO("message: " << r.message);
    CHECK(r.code == rt::ErrorCode::ok);
}

TEST_CASE("semantic verifier: an enum value the schema does not define is refused (E1)") {
    Parts p;
    p.kind = static_cast<fb::InterpolatorKind>(200);
    check_refused(document(p), rt::ErrorCode::invariant, "E1");
}

TEST_CASE("semantic verifier: an index into another vector is checked (A2)") {
    Parts p;
    p.timeline = 1;  // there is one timeline
    check_refused(document(p), rt::ErrorCode::invariant, "A2");
}

TEST_CASE("semantic verifier: NaN and infinite key values are refused (I5)") {
    for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity()}) {
        Parts p;
        p.values[4] = bad;
        check_refused(document(p), rt::ErrorCode::invariant, "I5");
    }
}

TEST_CASE("semantic verifier: ticks that do not increase are refused (T1)") {
    Parts p;
    p.ticks = {10, 10};
    check_refused(document(p), rt::ErrorCode::invariant, "T1");
}

TEST_CASE("semantic verifier: TicksPerSecond 0 is refused (D2)") {
    Parts p;
    p.ticks_per_second = 0;
    check_refused(document(p), rt::ErrorCode::invariant, "D2");
}

TEST_CASE("semantic verifier: counts that disagree with their vectors are refused (I2)") {
    Parts p;
    p.key_count = 3;  // three keys need nine values; there are six
    check_refused(document(p), rt::ErrorCode::invariant, "I2");
}

TEST_CASE("semantic verifier: a shared-subtable bomb is refused by the verifier's table limit") {
    // 999 sensors that are one Sensor table, whose 999 conditions are one
    // Condition table: about 8 KB that the default verifier would walk as
    // 999 x 999 tables. A compiler writes a tree, where each table has bytes
    // of its own, so Program::open allows size / 4 tables and refuses this
    // before any semantic pass (reliability.md §7 B.7).
    Builder b;
    auto condition = fb::CreateCondition(b, fb::Event::OnLClick);
    const std::vector<flatbuffers::Offset<fb::Condition>> conditions(999, condition);
    auto sensor = fb::CreateSensor(b, true, 0, b.CreateVector(conditions));
    const std::vector<flatbuffers::Offset<fb::Sensor>> sensors(999, sensor);
    auto sv = b.CreateVector(sensors);
    fb::DocumentBuilder db(b);
    db.add_format_version(&v1_0);
    db.add_sensors(sv);
    b.Finish(db.Finish(), fb::DocumentIdentifier());
    const std::vector<std::uint8_t> bytes = sealed(b);
    CHECK(bytes.size() < 9000);

    rt::Error e;
    CHECK(!rt::Program::open(bytes.data(), bytes.size(), &e).has_value());
    CHECK(e.code == rt::ErrorCode::malformed);

    // The default verifier options accept it, visiting about a million tables:
    // the limit, not the structure, is what refuses it.
    flatbuffers::Verifier plain(bytes.data(), bytes.size() - rt::trailer_size);
    CHECK(fb::VerifyDocumentBuffer(plain));
}
