// hsfanim_generate: deterministic, realistic HSF animation documents of a
// requested size, for benchmarks and size measurements (tests/bench/sizes).
//
//   hsfanim_generate keyframes [--size BYTES] [--seed N] [-o FILE|-]
//   hsfanim_generate markup    [--size BYTES] [--seed N] [-o FILE|-]
//   hsfanim_generate tree DIR  [--files N]    [--seed N]
//
// Why the output looks as it does:
// - Sizes of the compiled form against the XML depend on how numbers are
//   written, so numbers are written as exporters write them: positions with
//   2-4 decimals, unit quaternions with 6, angles with 1-2, colours in 0..1
//   with 3, trailing zeros dropped ("1.5", "0"); ticks increase with uneven
//   steps and occasional gaps (holds); values move smoothly (random walks
//   with inertia), not as white noise.
// - Every document lints without errors, warnings or notes: each interpolator
//   has exactly as many keys as its Timeline has ticks (fewer, or a multiple,
//   would be notes), instance sources write neither Active nor CurrentTick,
//   every sensor has one edge condition, every reference resolves.
// - Determinism: the same shape, size and seed give the same bytes on every
//   platform. The generator uses its own PRNG (the standard distributions are
//   implementation-defined) and only +, -, *, / and sqrt on doubles, which
//   IEEE 754 rounds exactly; no libm transcendental is called.
// - Speed: output goes through one buffer, numbers through std::to_chars on
//   fixed-point integers, so that 200 MB take seconds.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace {

constexpr std::string_view kUsage =
    "Usage: hsfanim_generate keyframes [--size BYTES] [--seed N] [-o FILE]\n"
    "       hsfanim_generate markup [--size BYTES] [--seed N] [-o FILE]\n"
    "       hsfanim_generate tree DIR [--files N] [--seed N]\n"
    "\n"
    "Writes deterministic, realistic HSF animation XML that lints clean.\n"
    "  keyframes  keyframe-heavy: thousands of animations with hundreds of keys,\n"
    "             every interpolator kind and modifier, nesting, instances, sensors\n"
    "             (default size 10M)\n"
    "  markup     markup-dense: many small animations, TargetObjects and sensors\n"
    "             (default size 4M)\n"
    "  tree       a directory tree of N small documents in subdirectories\n"
    "             (default 1000 files)\n"
    "\n"
    "Options:\n"
    "  -h, --help         show this help and exit\n"
    "  -o, --output FILE  write to FILE (default, or '-': standard output)\n"
    "      --size BYTES   approximate output size; suffixes k, M, G (powers of 1000)\n"
    "                     and Ki, Mi, Gi (powers of 1024)\n"
    "      --files N      number of files of the tree\n"
    "      --seed N       seed of the generator (default 1)\n"
    "      --stats        print what was written to standard error\n"
    "\n"
    "Exit status: 0 written, 2 usage error, 3 the output could not be written.\n";

constexpr std::uint64_t kDefaultSeed = 1;
constexpr std::uint64_t kDefaultKeyframesSize = 10'000'000;
constexpr std::uint64_t kDefaultMarkupSize = 4'000'000;
constexpr std::uint64_t kDefaultTreeFiles = 1000;

// ---- random numbers ---------------------------------------------------------------------

// xoshiro256** seeded through splitmix64 (Blackman and Vigna): fast, and the
// same sequence everywhere.
class Rng {
public:
    explicit Rng(std::uint64_t seed) {
        for (std::uint64_t& s : s_) {
            seed += 0x9e3779b97f4a7c15ULL;
            std::uint64_t z = seed;
            z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
            z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
            s = z ^ (z >> 31);
        }
    }

    std::uint64_t next() {
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }

    /// Uniform in [0, n); n > 0.
    std::uint32_t below(std::uint32_t n) { return static_cast<std::uint32_t>(((next() >> 32) * n) >> 32); }
    /// Uniform in [lo, hi].
    int range(int lo, int hi) {
        return lo + static_cast<int>(below(static_cast<std::uint32_t>(hi - lo + 1)));
    }
    /// Uniform in [0, 1).
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
    bool chance(double p) { return unit() < p; }
    template <class T, std::size_t N>
    const T& pick(const std::array<T, N>& a) {
        return a[below(static_cast<std::uint32_t>(N))];
    }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::array<std::uint64_t, 4> s_{};
};

// ---- output ---------------------------------------------------------------------------------

constexpr std::array<double, 7> kPow10 = {1, 10, 100, 1e3, 1e4, 1e5, 1e6};
constexpr std::array<std::int64_t, 7> kIntPow10 = {1, 10, 100, 1000, 10000, 100000, 1000000};

// A buffered sink: text is appended to a buffer that is written out in large
// blocks. size() counts everything written so far, flushed or not.
class Out {
public:
    explicit Out(std::FILE* f) : f_(f) { buf_.reserve(kBlock + (kBlock >> 2)); }
    Out(const Out&) = delete;
    Out& operator=(const Out&) = delete;

    void put(std::string_view s) {
        buf_.append(s);
        if (buf_.size() >= kBlock) flush();
    }
    void put(char c) { buf_.push_back(c); }

    template <class... A>
    void fmt(fmt::format_string<A...> f, A&&... a) {
        fmt::format_to(std::back_inserter(buf_), f, std::forward<A>(a)...);
        if (buf_.size() >= kBlock) flush();
    }

    void integer(std::int64_t v) {
        std::array<char, 24> tmp{};
        const auto r = std::to_chars(tmp.data(), tmp.data() + tmp.size(), v);
        buf_.append(tmp.data(), static_cast<std::size_t>(r.ptr - tmp.data()));
    }

    /// `v` rounded to `decimals` (0..6) decimals, trailing zeros dropped.
    void number(double v, int decimals) {
        const auto d = static_cast<std::size_t>(decimals);
        std::int64_t scaled = std::llround(v * kPow10[d]);
        if (scaled < 0) {
            buf_.push_back('-');
            scaled = -scaled;
        }
        const std::int64_t whole = scaled / kIntPow10[d];
        std::int64_t frac = scaled % kIntPow10[d];
        integer(whole);
        if (frac == 0) return;
        std::size_t digits = d;
        while (frac % 10 == 0) {
            frac /= 10;
            --digits;
        }
        buf_.push_back('.');
        std::array<char, 8> tmp{};
        for (std::size_t i = digits; i-- > 0;) {
            tmp[i] = static_cast<char>('0' + frac % 10);
            frac /= 10;
        }
        buf_.append(tmp.data(), digits);
    }

    /// Numbers separated by blanks.
    void numbers(const double* v, std::size_t n, int decimals) {
        for (std::size_t i = 0; i < n; ++i) {
            if (i > 0) buf_.push_back(' ');
            number(v[i], decimals);
        }
    }

    /// Call between items; the item functions above do not flush.
    void maybe_flush() {
        if (buf_.size() >= kBlock) flush();
    }

    std::uint64_t size() const { return written_ + buf_.size(); }

    /// Writes out what is buffered; false on a write error.
    bool finish() {
        flush();
        return !failed_ && std::fflush(f_) == 0;
    }

private:
    static constexpr std::size_t kBlock = std::size_t{1} << 20;

    void flush() {
        if (!buf_.empty() && std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size()) failed_ = true;
        written_ += buf_.size();
        buf_.clear();
    }

    std::FILE* f_;
    std::string buf_;
    std::uint64_t written_ = 0;
    bool failed_ = false;
};

// ---- smooth values --------------------------------------------------------------------------

// A point moving with inertia inside a box of half-width `extent`.
struct Walk3 {
    std::array<double, 3> p{}, v{};
    double extent = 10, accel = 0.05;

    void start(Rng& rng, double ext, double acc) {
        extent = ext;
        accel = acc;
        for (double& c : p) c = rng.uniform(-ext, ext) * 0.5;
        for (double& c : v) c = 0;
    }
    void step(Rng& rng, double dt) {
        for (std::size_t i = 0; i < 3; ++i) {
            v[i] = v[i] * 0.92 + rng.uniform(-accel, accel);
            p[i] += v[i] * dt;
            if (p[i] > extent || p[i] < -extent) {
                v[i] = -v[i];
                p[i] = std::clamp(p[i], -extent, extent);
            }
        }
    }
};

// A unit quaternion turning smoothly; successive keys stay in one hemisphere,
// as exporters write them.
struct QuatWalk {
    std::array<double, 4> q{0, 0, 0, 1}, w{};

    void start(Rng& rng, bool identity) {
        q = {0, 0, 0, 1};
        if (!identity) {
            for (double& c : q) c = rng.uniform(-1, 1);
            q[3] += 1.5;  // away from zero length
            normalize();
        }
        w = {};
    }
    void step(Rng& rng, double amount) {
        const std::array<double, 4> prev = q;
        for (std::size_t i = 0; i < 4; ++i) {
            w[i] = w[i] * 0.9 + rng.uniform(-amount, amount);
            q[i] += w[i];
        }
        normalize();
        if (q[0] * prev[0] + q[1] * prev[1] + q[2] * prev[2] + q[3] * prev[3] < 0) {
            for (double& c : q) c = -c;
        }
    }
    void normalize() {
        const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        for (double& c : q) c /= len;
    }
};

// A value wandering in [lo, hi].
struct Walk1 {
    double x = 0, v = 0, lo = 0, hi = 1, accel = 0.01;

    void start(Rng& rng, double l, double h, double acc) {
        lo = l;
        hi = h;
        accel = acc;
        x = rng.uniform(l, h);
        v = 0;
    }
    void step(Rng& rng) {
        v = v * 0.9 + rng.uniform(-accel, accel);
        x += v;
        if (x > hi || x < lo) {
            v = -v;
            x = std::clamp(x, lo, hi);
        }
    }
};

/// A unit vector with components of at most 4 decimals whose length is 1
/// within the compiler's normalisation (a written axis need not be exact).
std::array<double, 3> axis(Rng& rng) {
    static constexpr std::array<std::array<double, 3>, 9> kAxes = {{
        {0, 0, 1},
        {0, 1, 0},
        {1, 0, 0},
        {0, 0, 1},
        {0, 1, 0},
        {0, 0.995, 0.0998},
        {0.7071, 0.7071, 0},
        {0, -1, 0},
        {0.6, 0, 0.8},
    }};
    return rng.pick(kAxes);
}

// ---- the document ---------------------------------------------------------------------------

// What both document shapes share: the buffered sink, the generator, the
// tick and key writers.
class Writer {
public:
    Writer(Out& out, std::uint64_t seed) : out_(out), rng_(seed) {}

    struct Stats {
        std::uint64_t animations = 0, interpolators = 0, keys = 0, sensors = 0, target_objects = 0;
    };
    const Stats& stats() const { return stats_; }

protected:
    void indent(int depth) {
        for (int i = 0; i < depth; ++i) out_.put("  ");
    }

    void xml_header(std::string_view comment) {
        out_.put("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        out_.fmt("<!-- {} -->\n", comment);
    }

    // n strictly increasing ticks, mostly every 1-4 ticks with an occasional hold.
    const std::vector<std::int64_t>& make_ticks(std::size_t n, std::int64_t first) {
        ticks_.clear();
        std::int64_t t = first;
        const int step = rng_.range(1, 4);
        for (std::size_t i = 0; i < n; ++i) {
            ticks_.push_back(t);
            int gap = step + rng_.range(0, 1);
            if (rng_.chance(0.04)) gap += rng_.range(8, 60);
            t += gap;
        }
        return ticks_;
    }

    // A Timeline of n ticks: mostly plain; sometimes a Modifiers default or a
    // few entry modifiers (velocity curves), as animators set them.
    void timeline(int depth, std::size_t n, std::int64_t first = 0) {
        make_ticks(n, first);
        write_timeline(depth);
    }

    // The Timeline of the ticks make_ticks() made last.
    void write_timeline(int depth) {
        const std::vector<std::int64_t>& t = ticks_;
        indent(depth);
        const std::uint32_t style = rng_.below(10);
        if (style == 0) {
            out_.put("<Timeline Modifiers=\"b\">");
        } else {
            out_.put("<Timeline>");
        }
        for (std::size_t i = 0; i < t.size(); ++i) {
            if (i > 0) out_.put(' ');
            if (style == 1 && i > 0 && rng_.chance(0.05)) {
                static constexpr std::array<std::string_view, 5> kEntry = {"[d ", "[b ", "[ea ", "[l ",
                                                                           "[[t 0.5 0 -0.5] "};
                out_.put(rng_.pick(kEntry));
                out_.integer(t[i]);
                out_.put(']');
            } else {
                out_.integer(t[i]);
            }
        }
        out_.put("</Timeline>\n");
        out_.maybe_flush();
    }

    std::int64_t last_tick() const { return ticks_.back(); }

    using Lines = std::vector<std::string>;

    /// A Sensor; each Condition and Action is given as the text of its attributes.
    void sensor(std::string_view name, std::string_view attributes, const Lines& conditions,
                const Lines& actions) {
        ++stats_.sensors;
        out_.fmt("  <Sensor Name=\"{}\"{}>\n", name, attributes);
        for (const std::string& c : conditions) out_.fmt("    <Condition {}/>\n", c);
        for (const std::string& a : actions) out_.fmt("    <Action {}/>\n", a);
        out_.put("  </Sensor>\n");
        out_.maybe_flush();
    }

    /// Every key writer below counts its interpolator and keys.
    void counted(std::size_t n) {
        ++stats_.interpolators;
        stats_.keys += n;
    }

    // ---- numeric interpolators --------------------------------------------------------

    enum class PosStyle {
        linear,
        spline_default,
        spline_keys,
        tcb,
        ease,
        follow_path,
        follow_keys,
        eased_default
    };

    PosStyle pos_style(bool trail) {
        static constexpr std::array<PosStyle, 20> kStyles = {
            PosStyle::linear,
            PosStyle::linear,
            PosStyle::linear,
            PosStyle::linear,
            PosStyle::linear,
            PosStyle::linear,
            PosStyle::linear,
            PosStyle::spline_default,
            PosStyle::spline_default,
            PosStyle::spline_default,
            PosStyle::spline_keys,
            PosStyle::spline_keys,
            PosStyle::tcb,
            PosStyle::tcb,
            PosStyle::ease,
            PosStyle::ease,
            PosStyle::follow_path,
            PosStyle::follow_path,
            PosStyle::follow_keys,
            PosStyle::eased_default,
        };
        for (;;) {
            const PosStyle s = rng_.pick(kStyles);
            // A trail has no orientation: no follow path there.
            if (!trail || (s != PosStyle::follow_path && s != PosStyle::follow_keys)) return s;
        }
    }

    // PosInterpolator or TrailInterpolator with n keys along a smooth path.
    void pos_keys(int depth, std::string_view element, std::string_view name, std::size_t n, bool trail,
                  std::string_view extra_attributes = {}) {
        const PosStyle style = pos_style(trail);
        const int dec = rng_.range(2, 4);
        indent(depth);
        out_.fmt("<{} Name=\"{}\"{}", element, name, extra_attributes);
        switch (style) {
            case PosStyle::spline_default:
                out_.put(" Modifiers=\"b\"");
                break;
            case PosStyle::follow_path:
                out_.put(rng_.chance(0.5) ? " Modifiers=\"b\" FollowPath=\"1\" Direction=\"[1 0 0]\""
                                          : " FollowPath=\"1\" Direction=\"0 0 1\"");
                break;
            case PosStyle::eased_default:
                out_.put(" Modifiers=\"[ea] l\"");
                break;
            default:
                break;
        }
        out_.put('>');
        walk_.start(rng_, rng_.uniform(0.5, 40), rng_.uniform(0.002, 0.05));
        const double dt = 1.0;
        for (std::size_t i = 0; i < n; ++i) {
            if (i > 0) out_.put(' ');
            // '*' holds the previous value: now and then on a middle key.
            if (i > 0 && i + 1 < n && rng_.chance(0.01)) {
                out_.put('*');
                continue;
            }
            walk_.step(rng_, dt);
            out_.put('[');
            switch (style) {
                case PosStyle::linear:
                    if (rng_.chance(0.02)) out_.put("d ");
                    break;
                case PosStyle::spline_default:
                    if (rng_.chance(0.03)) out_.put(rng_.chance(0.5) ? "l " : "d ");
                    break;
                case PosStyle::spline_keys:
                    out_.put("b ");
                    break;
                case PosStyle::tcb:
                    if (rng_.chance(0.1)) {
                        out_.put("[t ");
                        out_.number(rng_.uniform(-0.5, 0.8), 2);
                        out_.put(' ');
                        out_.number(rng_.uniform(-0.5, 0.5), 2);
                        out_.put(' ');
                        out_.number(rng_.uniform(-0.5, 0.5), 2);
                        out_.put("] ");
                    } else {
                        out_.put("t ");
                    }
                    break;
                case PosStyle::ease:
                    if (rng_.chance(0.3)) out_.put(rng_.chance(0.5) ? "[ea] " : "[ea] b ");
                    break;
                case PosStyle::follow_keys:
                    out_.put(rng_.chance(0.7) ? "f " : "fl ");
                    break;
                case PosStyle::follow_path:
                case PosStyle::eased_default:
                    break;
            }
            out_.numbers(walk_.p.data(), 3, dec);
            out_.put(']');
        }
        counted(n);
        out_.fmt("</{}>\n", element);
        out_.maybe_flush();
    }

    void quat_keys(int depth, std::string_view name, std::size_t n) {
        const std::uint32_t style = rng_.below(8);  // 0-3 SLERP, 4 l, 5 squad default, 6 squad keys, 7 spins
        const bool blank = rng_.chance(0.15);       // "[ 0 0 0 1]", as HOOPS writes it
        indent(depth);
        out_.fmt("<QuatRotInterpolator Name=\"{}\"", name);
        if (style == 4) out_.put(" Modifiers=\"l\"");
        if (style == 5) out_.put(" Modifiers=\"b\"");
        out_.put('>');
        quat_.start(rng_, rng_.chance(0.3));
        const double amount = rng_.uniform(0.002, 0.02);
        for (std::size_t i = 0; i < n; ++i) {
            if (i > 0) out_.put(' ');
            if (i > 0) quat_.step(rng_, amount);
            out_.put(blank ? "[ " : "[");
            if (style == 7 && rng_.chance(0.05)) {
                out_.put("[es 1] l ");
            } else if (rng_.chance(0.01)) {
                out_.put("[ea] ");
            }
            if (style == 6) out_.put("b ");
            out_.numbers(quat_.q.data(), 4, 6);
            out_.put(']');
        }
        counted(n);
        out_.put("</QuatRotInterpolator>\n");
        out_.maybe_flush();
    }

    void axis_keys(int depth, std::string_view name, std::size_t n) {
        indent(depth);
        out_.fmt("<AxisRotInterpolator Name=\"{}\"", name);
        const std::uint32_t style = rng_.below(6);
        if (style < 4) {
            const std::array<double, 3> a = axis(rng_);
            out_.put(style < 2 ? " Modifiers=\"[v " : " Modifiers=\"v ");
            out_.numbers(a.data(), 3, 4);
            out_.put(style < 2 ? "]\"" : "\"");
        }
        out_.put('>');
        Walk1 angle;
        angle.start(rng_, -170, 170, rng_.uniform(0.2, 2.0));
        const int dec = rng_.range(1, 2);
        const bool spin = rng_.chance(0.2);  // a turntable: angles keep growing, no wrap
        for (std::size_t i = 0; i < n; ++i) {
            if (i > 0) out_.put(' ');
            angle.step(rng_);
            const double value = spin ? static_cast<double>(i) * 7.5 : angle.x;
            if (style == 5 && rng_.chance(0.1)) {
                out_.put(rng_.chance(0.5) ? "[b " : "[");
                out_.number(value, dec);
                out_.put(']');
            } else {
                out_.number(value, dec);
            }
        }
        counted(n);
        out_.put("</AxisRotInterpolator>\n");
        out_.maybe_flush();
    }

    // Scale and colour keys: three components wandering in [lo, hi], written
    // with 3 decimals, now and then with `key_modifier` of their own.
    void triple_keys(int depth, std::string_view element, std::string_view name, std::string_view attributes,
                     std::size_t n, double lo, double hi, double accel, bool uniform,
                     std::string_view key_modifier) {
        indent(depth);
        out_.fmt("<{} Name=\"{}\"{}>", element, name, attributes);
        std::array<Walk1, 3> c;
        for (Walk1& w : c) w.start(rng_, lo, hi, accel);
        for (std::size_t i = 0; i < n; ++i) {
            if (i > 0) out_.put(' ');
            for (Walk1& w : c) w.step(rng_);
            std::array<double, 3> v = {c[0].x, c[1].x, c[2].x};
            if (uniform) v[1] = v[2] = v[0];
            out_.put('[');
            if (!key_modifier.empty() && rng_.chance(0.02)) out_.put(key_modifier);
            out_.numbers(v.data(), 3, 3);
            out_.put(']');
        }
        counted(n);
        out_.fmt("</{}>\n", element);
        out_.maybe_flush();
    }

    void scale_keys(int depth, std::string_view name, std::size_t n) {
        const bool spline = rng_.chance(0.2);
        const bool uniform = rng_.chance(0.5);
        triple_keys(depth, "ScaleInterpolator", name, spline ? " Modifiers=\"b\"" : "", n, 0.6, 1.6, 0.004,
                    uniform,
                    spline             ? ""
                    : rng_.chance(0.5) ? "l "
                                       : "c ");
    }

    void color_keys(int depth, std::string_view name, std::size_t n) {
        static constexpr std::array<std::string_view, 6> kType = {"",
                                                                  " Type=\"diffuse\"",
                                                                  " Type=\"diffuse\"",
                                                                  " Type=\"specular\"",
                                                                  " Type=\"transmission\"",
                                                                  " Type=\"all\""};
        static constexpr std::array<std::string_view, 5> kGeom = {
            " GeomType=\"faces\"", " GeomType=\"faces\"", " GeomType=\"faces,edges\"",
            " GeomType=\"lines markers\"", ""};
        const std::string attributes = fmt::format("{}{}", rng_.pick(kType), rng_.pick(kGeom));
        triple_keys(depth, "ColorInterpolator", name, attributes, n, 0, 1, 0.01, false, "d ");
    }

    // Modelling matrices in HOOPS order (row vectors): the rows are the images
    // of the axes under a rotation times a uniform scale, then the translation.
    void matrix_keys(int depth, std::string_view name, std::size_t n) {
        indent(depth);
        out_.fmt("<MatrixInterpolator Name=\"{}\"{}>", name, rng_.chance(0.3) ? " Modifiers=\"d\"" : "");
        quat_.start(rng_, false);
        walk_.start(rng_, rng_.uniform(1, 20), 0.02);
        Walk1 scale;
        scale.start(rng_, 0.5, 2, 0.005);
        const bool scaled = rng_.chance(0.3);
        for (std::size_t i = 0; i < n; ++i) {
            if (i > 0) out_.put(' ');
            quat_.step(rng_, 0.01);
            walk_.step(rng_, 1);
            scale.step(rng_);
            const auto& [x, y, z, w] = quat_.q;
            const double s = scaled ? scale.x : 1;
            const std::array<double, 16> m = {
                s * (1 - 2 * (y * y + z * z)),
                s * 2 * (x * y + z * w),
                s * 2 * (x * z - y * w),
                0,
                s * 2 * (x * y - z * w),
                s * (1 - 2 * (x * x + z * z)),
                s * 2 * (y * z + x * w),
                0,
                s * 2 * (x * z + y * w),
                s * 2 * (y * z - x * w),
                s * (1 - 2 * (x * x + y * y)),
                0,
                walk_.p[0],
                walk_.p[1],
                walk_.p[2],
                1,
            };
            out_.put('[');
            for (std::size_t k = 0; k < 16; ++k) {
                if (k > 0) out_.put(' ');
                out_.number(m[k], k >= 12 ? 3 : 6);
            }
            out_.put(']');
        }
        counted(n);
        out_.put("</MatrixInterpolator>\n");
        out_.maybe_flush();
    }

    // ---- string interpolators -----------------------------------------------------------

    // SegSwitch, AttSwitch, SegMove, VertexMorph, ColorMorph: one quoted
    // descriptor per key, drawn from `choices` descriptors `prefix`<k>`suffix`.
    void string_keys(int depth, std::string_view element, std::string_view name, std::string_view attributes,
                     std::size_t n, std::string_view prefix, std::string_view suffix, int choices,
                     bool discrete_keys) {
        indent(depth);
        out_.fmt("<{} Name=\"{}\"{}>", element, name, attributes);
        int k = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (i > 0) out_.put(' ');
            k = rng_.chance(0.7) ? (k + 1) % choices : rng_.range(0, choices - 1);
            const bool d = discrete_keys && rng_.chance(0.1);
            if (d) out_.put("[d ");
            out_.fmt("\"{}{}{}\"", prefix, k, suffix);
            if (d) out_.put(']');
        }
        counted(n);
        out_.fmt("</{}>\n", element);
        out_.maybe_flush();
    }

    void instance_create_keys(int depth, std::string_view name, std::size_t n, std::string_view where) {
        static constexpr std::array<std::string_view, 6> kParts = {"bolt_m8", "bolt_m10", "nut_m8",
                                                                   "washer",  "bracket",  "cap"};
        static constexpr std::array<std::string_view, 6> kColours = {
            "faces = red", "faces = green", "faces = blue, edges = black", "faces = grey", "",
            "faces = gold"};
        indent(depth);
        out_.fmt("<InstanceCreateInterpolator Name=\"{}\">", name);
        for (std::size_t i = 0; i < n; ++i) {
            if (i > 0) out_.put(' ');
            out_.fmt("\"{}/copies/c{}$$SPATH:MODEL/library/{}$${}\"", where, i, rng_.pick(kParts),
                     rng_.pick(kColours));
        }
        counted(n);
        out_.put("</InstanceCreateInterpolator>\n");
        out_.maybe_flush();
    }

    Out& out_;
    Rng rng_;
    Stats stats_;

private:
    std::vector<std::int64_t> ticks_;
    Walk3 walk_;
    QuatWalk quat_;
};

// ---- the keyframes shape ------------------------------------------------------------------

// A plant of work cells. Each cell has robots (a travelling base with a
// position and heading, an arm nested in it and a gripper nested in the arm),
// an instanced twin arm, and optionally a status lamp, a welding torch with
// its trail, a display (frames and styles), a morphing part, a fixture moved
// by matrices and a conveyor (segment moves, instance creation), plus the
// sensors that start, pause and report them. The first cell has everything.
class KeyframesDocument : public Writer {
public:
    KeyframesDocument(Out& out, std::uint64_t seed, std::uint64_t target, bool complete_first)
        : Writer(out, seed), target_(target), complete_first_(complete_first) {
        // Key counts reach "hundreds" from 1 MB on; smaller documents scale them down, to
        // a twentieth at most, so that one cell of every kind still fits a small budget.
        scale_ = std::clamp(static_cast<double>(target) / 1e6, 0.05, 1.0);
    }

    void run(std::uint64_t seed) {
        xml_header(
            fmt::format("written by hsfanim_generate: shape keyframes, seed {}, size {}", seed, target_));
        out_.put(
            "<Animdef Name=\"plant\" Version=\"1.0\" Vendor=\"hsfanim_generate\" TicksPerSecond=\"30\">\n");
        static constexpr std::string_view kFooter = "</Animdef>\n";
        std::uint64_t cell_bytes = 0;
        for (std::uint32_t cell = 0;; ++cell) {
            const std::uint64_t used = out_.size() + kFooter.size();
            if (used >= target_ && cell > 0) break;
            // The last cell is scaled down to what remains of the budget.
            const std::uint64_t remaining = target_ > used ? target_ - used : 0;
            double fit = 1;
            if (cell > 0) {
                const double average = static_cast<double>(cell_bytes) / cell;
                if (static_cast<double>(remaining) < average) fit = static_cast<double>(remaining) / average;
            }
            const std::uint64_t before = out_.size();
            write_cell(cell, fit);
            if (fit == 1)
                cell_bytes += out_.size() - before;
            else
                cell_bytes += static_cast<std::uint64_t>(static_cast<double>(out_.size() - before) / fit);
        }
        out_.put(kFooter);
    }

private:
    std::size_t keys(int lo, int hi, double fit) {
        const double n = rng_.range(lo, hi) * scale_ * fit;
        const auto k = static_cast<std::size_t>(n);
        return std::max<std::size_t>(k, 2);
    }

    // A top-level animation whose interpolators, written by `body(n)`, have
    // the n keys of its Timeline.
    template <class Body>
    void animation(const std::string& name, const std::string& attributes, std::size_t n, Body&& body) {
        open_animation(1, name, attributes);
        timeline(2, n);
        body(n);
        close_animation(1);
    }

    void open_animation(int depth, std::string_view name, std::string_view attributes) {
        ++stats_.animations;
        indent(depth);
        out_.fmt("<Animation Name=\"{}\"{}>\n", name, attributes);
    }
    void close_animation(int depth) {
        indent(depth);
        out_.put("</Animation>\n");
    }

    void target_object(std::string_view name, std::string_view path, bool pivot) {
        ++stats_.target_objects;
        out_.fmt("  <TargetObject Name=\"{}\" Path=\"{}\"", name, path);
        if (pivot) {
            const std::array<double, 3> p = {rng_.uniform(-1, 1), rng_.uniform(0, 1.5), rng_.uniform(-1, 1)};
            const bool bracket = rng_.chance(0.5);
            out_.put(bracket ? " Pivot=\"[" : " Pivot=\"");
            out_.numbers(p.data(), 3, 3);
            out_.put(bracket ? "]\"" : "\"");
        }
        out_.put("/>\n");
    }

    void write_cell(std::uint32_t cell, double fit) {
        const bool all = complete_first_ && cell == 0;
        const std::string c = fmt::format("cell_{:05}", cell);
        const std::string where = fmt::format("SPATH:MODEL/plant/line_{:03}/{}", cell / 40, c);
        const int robots = all ? 2 : rng_.range(1, 3);
        std::vector<std::string> robot_names;

        for (int r = 1; r <= robots; ++r) {
            const std::string rb = fmt::format("{}_r{}", c, r);
            robot_names.push_back(rb);
            const std::string base = fmt::format("{}/robot_{}", where, r);
            target_object(rb + "_base", base, true);
            target_object(rb + "_arm", base + "/arm", true);
            target_object(rb + "_grip", base + "/arm/gripper", false);

            const std::size_t n1 = keys(50, 300, fit);
            open_animation(
                1, rb, fmt::format(" Target=\"TOB:{}_base\"{}", rb, rng_.chance(0.6) ? " Loop=\"1\"" : ""));
            timeline(2, n1);
            pos_keys(2, "PosInterpolator", "travel", n1, false);
            if (all || rng_.chance(0.8)) {
                quat_keys(2, "heading", n1);
            }
            const std::size_t n2 = keys(50, 300, fit);
            open_animation(2, "arm", fmt::format(" Target=\"TOB:{}_arm\"", rb));
            timeline(2 + 1, n2);
            axis_keys(3, "shoulder", n2);
            const std::size_t n3 = keys(30, 200, fit);
            // The gripper has no Target: it inherits TOB:..._arm, and closes late in the cycle.
            open_animation(3, "gripper", "");
            timeline(4, n3, rng_.range(0, 40));
            scale_keys(4, "close", n3);
            close_animation(3);
            close_animation(2);
            close_animation(1);
            if (all || rng_.chance(0.5)) {
                ++stats_.animations;
                out_.fmt(
                    "  <Animation Name=\"{}_twin\" Target=\"SPATH:{}/twin_arm\" InstanceOf=\"{}/arm\" "
                    "Delay=\"{}\"/>\n",
                    rb, base.substr(6), rb, rng_.range(5, 60));
            }
        }

        const bool lamp = all || rng_.chance(0.7);
        if (lamp) {
            animation(c + "_lamp", fmt::format(" Target=\"{}/lamp\" Loop=\"1\"", where), keys(40, 300, fit),
                      [&](std::size_t n) { color_keys(2, "status", n); });
        }
        const bool weld = all || rng_.chance(0.5);
        if (weld) write_weld(c, where, keys(60, 300, fit));
        if (all || rng_.chance(0.3)) {
            animation(c + "_display", fmt::format(" Target=\"{}/display\" Loop=\"1\"", where),
                      keys(12, 80, fit), [&](std::size_t n) {
                          string_keys(2, "SegSwitchInterpolator", "frames", "", n,
                                      where + "/display/frames/f", "", 12, false);
                          string_keys(2, "AttSwitchInterpolator", "styles", "", n, "SPATH:MODEL/styles/mode_",
                                      "", 4, false);
                      });
        }
        if (all || rng_.chance(0.25)) {
            animation(c + "_part", fmt::format(" Target=\"TID:{}\"", 1000 + cell), keys(12, 80, fit),
                      [&](std::size_t n) {
                          string_keys(2, "VertexMorphInterpolator", "shape", "", n, "SPATH:", "", 8, true);
                          string_keys(2, "ColorMorphInterpolator", "heat",
                                      rng_.chance(0.5) ? " UseFIndex=\"1\"" : " UseFIndex=\"0\"", n,
                                      "SPATH:", "", 8, true);
                      });
        }
        if (all || rng_.chance(0.35)) {
            animation(c + "_fixture", fmt::format(" Target=\"HKEY:-{}\"", 4096 + cell * 16),
                      keys(30, 160, fit), [&](std::size_t n) { matrix_keys(2, "pose", n); });
        }
        if (all || rng_.chance(0.25)) {
            animation(c + "_conveyor", fmt::format(" Target=\"{}/conveyor/box\"", where), keys(12, 60, fit),
                      [&](std::size_t n) {
                          string_keys(2, "SegMoveInterpolator", "relocate", "", n, where + "/conveyor/slot_",
                                      "/box", 6, false);
                          instance_create_keys(2, "output", n, where);
                      });
        }
        if (all && cell == 0) {
            // The camera flies through the plant once; its position and target have their own keys.
            const std::size_t n = keys(60, 200, fit);
            animation("fly_through", " Target=\"SPATH:SCENE/POSITION\"", n,
                      [&](std::size_t k) { pos_keys(2, "PosInterpolator", "path", k, false); });
            animation("look_at", " Target=\"SPATH:SCENE/TARGET\"", n,
                      [&](std::size_t k) { pos_keys(2, "PosInterpolator", "aim", k, false); });
        }

        write_sensors(c, where, robot_names, weld, lamp);
    }

    // The torch, started by a sensor: a seam and the bead it leaves. Its
    // AccelTime and DecelTime are drawn after its ticks, so that they fit.
    void write_weld(const std::string& c, const std::string& where, std::size_t n) {
        target_object(c + "_torch", where + "/torch", false);
        make_ticks(n, 0);
        const std::int64_t ease = std::min<std::int64_t>(rng_.range(0, 8), last_tick() / 2);
        open_animation(1, c + "_weld",
                       fmt::format(" Target=\"TOB:{}_torch\" Active=\"0\" AccelTime=\"{}\" DecelTime=\"{}\"",
                                   c, ease, ease / 2));
        write_timeline(2);
        pos_keys(2, "PosInterpolator", "seam", n, false);
        pos_keys(2, "TrailInterpolator", "bead", n, true,
                 rng_.chance(0.5) ? " Type=\"forward\" Color=\"lines = orange\" Weight=\"2\" Style=\"----\""
                                  : " Type=\"full\"");
        close_animation(1);
    }

    void write_sensors(const std::string& c, const std::string& where, const std::vector<std::string>& robots,
                       bool weld, bool lamp) {
        const std::string& r1 = robots.front();
        const std::string object = where.substr(6);  // without "SPATH:"
        if (weld) {
            sensor(c + "_start", "",
                   {fmt::format("Target=\"TOB:{}_base\" Event=\"ONLCLICK\" IdleOnly=\"1\"", r1)},
                   {fmt::format("Target=\"ANIM:{}_weld\" Type=\"ACTIVATE\" Value=\"{}\"", c,
                                rng_.range(0, 10))});
            sensor(c + "_done", "", {fmt::format("Target=\"ANIM:{}_weld\" Event=\"ONANIMFINISHED\"", c)},
                   {fmt::format("Target=\"ANIM:{}/arm/gripper\" Type=\"RESET\"", r1),
                    fmt::format("Type=\"INFOTEXT\" Value=\"{}: seam welded\"", c),
                    fmt::format("Type=\"DOACTION\" Value=\"{}_welded\"", c)});
            sensor(c + "_log", "", {fmt::format("Event=\"ONSENSORACTION\" Value=\"{}_welded\"", c)},
                   {fmt::format("Type=\"$log\" Value=\"{} done\"", c)});
        }
        Lines pause, resume;
        for (const std::string& r : robots) {
            pause.push_back(fmt::format("Target=\"ANIM:{}\" Type=\"DEACTIVATE\"", r));
            resume.push_back(fmt::format("Target=\"ANIM:{}\" Type=\"CONTINUE\"", r));
        }
        sensor(c + "_pause", "",
               {fmt::format("Target=\"SPATH:{}/stop_button\" Event=\"ONLCLICK\"", object),
                fmt::format("Target=\"ANIM:{}\" Event=\"ONANIMRUNNING\"", r1)},
               pause);
        sensor(c + "_resume", "",
               {fmt::format("Target=\"SPATH:{}/start_button\" Event=\"ONLCLICK\"", object),
                fmt::format("Target=\"ANIM:{}\" Event=\"ONANIMRUNNING\" Invert=\"1\"", r1)},
               resume);
        if (lamp && rng_.chance(0.5)) {
            sensor(c + "_hover", "", {fmt::format("Target=\"SPATH:{}/lamp\" Event=\"ONMOUSEENTER\"", object)},
                   {fmt::format("Type=\"INFOTEXT\" Value=\"{} status lamp\"", c)});
        }
    }

    std::uint64_t target_;
    bool complete_first_;
    double scale_ = 1;
};

// ---- the markup shape ---------------------------------------------------------------------

// A product showroom: halls of stands, each product a TargetObject (with
// SubTargets) enclosing its small opening animation, a highlight animation
// and a spin, and the sensors of a viewer: hover highlights and tooltips,
// clicks that open, load details or web pages, chains and switches. Much
// markup, short key lists, many names.
class MarkupDocument : public Writer {
public:
    MarkupDocument(Out& out, std::uint64_t seed, std::uint64_t target) : Writer(out, seed), target_(target) {}

    void run(std::uint64_t seed) {
        xml_header(fmt::format("written by hsfanim_generate: shape markup, seed {}, size {}", seed, target_));
        out_.put(
            "<Animdef xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
            "xsi:noNamespaceSchemaLocation=\"http://www.openhsf.org/specification/extensions/published/"
            "hsfanimation.xsd\" Name=\"showroom\" Version=\"1.0\" Vendor=\"hsfanim_generate\" "
            "TicksPerSecond=\"10\" "
            "File=\"stages/showroom.hsf\">\n");
        static constexpr std::string_view kFooter = "</Animdef>\n";
        // A shared definition that products instance.
        out_.put(
            "  <Animation Name=\"nod\" Target=\"SPATH:MODEL/showroom/mascot\" Loop=\"1\" RLoop=\"1\">\n");
        out_.put("    <Timeline>0 5 10</Timeline>\n");
        out_.put(
            "    <AxisRotInterpolator Name=\"tilt\" Modifiers=\"[v 1 0 0]\">0 12.5 "
            "0</AxisRotInterpolator>\n");
        out_.put("  </Animation>\n");
        ++stats_.animations;
        for (std::uint32_t item = 0; item == 0 || out_.size() + kFooter.size() < target_; ++item) {
            product(item);
            out_.maybe_flush();
        }
        out_.put(kFooter);
    }

private:
    static constexpr std::array<std::string_view, 12> kThings = {"door",  "drawer", "lid",   "panel",
                                                                 "hatch", "flap",   "cover", "valve",
                                                                 "lever", "knob",   "tray",  "shutter"};
    static constexpr std::array<std::string_view, 10> kMaterials = {
        "oak veneer",      "brushed steel", "anodised aluminium", "walnut",          "glass",
        "ABS, matt black", "cast iron",     "birch plywood",      "stainless steel", "polycarbonate"};

    // n keys from a rest pose (zeros, or a random start for colours) to an end
    // pose, along one axis for positions: an opening, a slide, a glow.
    void small_keys(int depth, std::string_view element, std::string_view name, std::string_view attributes,
                    std::size_t n, std::size_t arity, double lo, double hi, int dec, bool bracket) {
        indent(depth);
        out_.fmt("<{} Name=\"{}\"{}>", element, name, attributes);
        std::array<double, 3> from{}, to{};
        const bool rest = lo <= 0 && hi >= 0;
        const std::uint32_t only = arity == 3 && rest ? rng_.below(3) : 3;
        for (std::size_t k = 0; k < arity; ++k) {
            from[k] = rest ? 0 : rng_.uniform(lo, hi);
            to[k] = only == 3 || only == k ? rng_.uniform(lo, hi) : 0;
        }
        for (std::size_t i = 0; i < n; ++i) {
            if (i > 0) out_.put(' ');
            if (bracket) out_.put('[');
            const double t = static_cast<double>(i) / static_cast<double>(n - 1);
            for (std::size_t k = 0; k < arity; ++k) {
                if (k > 0) out_.put(' ');
                out_.number(from[k] + (to[k] - from[k]) * t, dec);
            }
            if (bracket) out_.put(']');
        }
        out_.fmt("</{}>\n", element);
        counted(n);
    }

    void product(std::uint32_t item) {
        const std::string p = fmt::format("p{:05}", item);
        const std::string path =
            fmt::format("MODEL/showroom/hall_{}/stand_{:03}/{}", item / 400, (item / 8) % 50, p);
        const std::string_view thing = rng_.pick(kThings);
        const std::string_view material = rng_.pick(kMaterials);

        // The product, enclosing its opening animation (which targets the alias).
        ++stats_.target_objects;
        out_.fmt("  <TargetObject Name=\"{}\" Path=\"SPATH:{}\" Pivot=\"", p, path);
        const std::array<double, 3> pivot = {rng_.uniform(-0.6, 0.6), 0, rng_.uniform(-0.3, 0.3)};
        out_.numbers(pivot.data(), 3, 2);
        out_.put('"');
        if (rng_.chance(0.3)) out_.put(" Collision=\"1\"");
        if (rng_.chance(0.2)) out_.put(" Rotation=\"0 0 0.382683 0.92388\" Scale=\"1 1 1\"");
        out_.put(">\n");
        if (rng_.chance(0.5)) {
            out_.fmt("    <SubTarget Name=\"badge\" Type=\"FACES\" Indices=\"{} {} {} {}\"/>\n", item % 64,
                     item % 64 + 1, item % 64 + 2, item % 64 + 3);
            out_.put("    <SubTarget Name=\"frame\" Type=\"GEOMETRY\" Indices=\"0 2\"/>\n");
        }
        if (rng_.chance(0.2))
            out_.fmt("    <SubTarget Name=\"corners\" Type=\"VERTICES\" Indices=\"0 7 56 63\"/>\n");
        const bool rotate = rng_.chance(0.6);
        ++stats_.animations;
        out_.fmt("    <Animation Name=\"{}_open\" Active=\"0\">\n", p);
        const std::size_t n = static_cast<std::size_t>(rng_.range(2, 4));
        timeline(3, n);
        if (rotate) {
            small_keys(3, "AxisRotInterpolator", "hinge", " Modifiers=\"[v 0 1 0]\"", n, 1, -110, 110, 1,
                       false);
        } else {
            small_keys(3, "PosInterpolator", "slide", "", n, 3, -0.5, 0.5, 2, true);
        }
        out_.put("    </Animation>\n");
        out_.put("  </TargetObject>\n");

        ++stats_.animations;
        out_.fmt("  <Animation Name=\"{}_glow\" Target=\"TOB:{}\" Active=\"0\">\n", p, p);
        timeline(2, 2);
        small_keys(2, "ColorInterpolator", "light", " GeomType=\"faces\"", 2, 3, 0.2, 1, 2, true);
        out_.put("  </Animation>\n");

        const bool spin = rng_.chance(0.3);
        if (spin) {
            ++stats_.animations;
            out_.fmt(
                "  <Animation Name=\"{}_spin\" Target=\"SPATH:{}/turntable\" Active=\"0\" Loop=\"{}\">\n", p,
                path, rng_.range(1, 3));
            out_.put("    <Timeline>0 40</Timeline>\n");
            out_.put(
                "    <AxisRotInterpolator Name=\"spin\" Modifiers=\"[v 0 1 0]\">0 "
                "360</AxisRotInterpolator>\n");
            out_.put("  </Animation>\n");
            counted(2);
        }
        if (rng_.chance(0.15)) {
            ++stats_.animations;
            out_.fmt("  <Animation Name=\"{}_nod\" Target=\"TOB:{}\" InstanceOf=\"nod\" Delay=\"{}\"/>\n", p,
                     p, rng_.range(0, 20));
        }

        const std::string tob = fmt::format("Target=\"TOB:{}\"", p);
        sensor(p + "_enter", "", {tob + " Event=\"ONMOUSEENTER\""},
               {fmt::format("Target=\"ANIM:{}_glow\" Type=\"RESTART\"", p),
                fmt::format("Type=\"INFOTEXT\" Value=\"{} {}, {}\"", p, thing, material)});
        sensor(p + "_leave", "", {tob + " Event=\"ONMOUSELEAVE\""},
               {fmt::format("Target=\"ANIM:{}_glow\" Type=\"RESET\"", p)});
        Lines click = {fmt::format("Target=\"ANIM:{}_open\" Type=\"ACTIVATE\"", p)};
        if (spin) {
            click.push_back(
                fmt::format("Target=\"ANIM:{}_spin\" Type=\"RESTART\" Delay=\"{}\"", p, rng_.range(5, 30)));
        }
        sensor(p + "_click", "", {tob + " Event=\"ONLCLICK\" IdleOnly=\"1\""}, click);

        switch (rng_.below(5)) {
            case 0:
                sensor(
                    p + "_detail", "",
                    {fmt::format("Target=\"SPATH:{}/info_icon\" Event=\"ONLCLICK\"", path)},
                    {fmt::format("Type=\"LOADFILE\" Value=\"file:parts/{}.hsf,segment:{}_detail\"", p, p)});
                break;
            case 1:
                sensor(p + "_manual", "",
                       {fmt::format("Target=\"SPATH:{}/manual_icon\" Event=\"ONLCLICK\"", path)},
                       {fmt::format("Type=\"LOADURL\" Value=\"https://example.com/catalogue/{}.html\"", p),
                        "Type=\"$play_sound\" Value=\"sounds/click.wav\""});
                break;
            case 2:
                // A lock that disarms the click sensor, and a key that re-arms it later.
                sensor(p + "_lock", "", {fmt::format("Target=\"SPATH:{}/lock\" Event=\"ONLCLICK\"", path)},
                       {fmt::format("Target=\"SSR:{}_click\" Type=\"DEACTIVATE\"", p)});
                sensor(p + "_unlock", fmt::format(" Delay=\"{}\"", rng_.range(0, 20)),
                       {fmt::format("Target=\"SPATH:{}/key\" Event=\"ONLCLICK\"", path)},
                       {fmt::format("Target=\"SSR:{}_click\" Type=\"ACTIVATE\"", p)});
                sensor(p + "_armed", "",
                       {fmt::format("Target=\"SSR:{}_unlock\" Event=\"ONSENSORACTIVATED\"", p)},
                       {tob + " Type=\"INFOTEXT\" Value=\"unlocked\""});
                break;
            case 3:
                sensor(p + "_opened", "",
                       {fmt::format("Target=\"ANIM:{}_open\" Event=\"ONANIMFINISHED\"", p)},
                       {fmt::format("Type=\"DOACTION\" Value=\"{}_opened\"", p)});
                sensor(p + "_react", "",
                       {fmt::format("Event=\"ONSENSORACTION\" Value=\"{}_opened\"", p),
                        fmt::format("Target=\"SSR:{}_click\" Event=\"ONSENSORACTIVE\"", p)},
                       {fmt::format("Target=\"ANIM:{}_glow\" Type=\"CONTINUE\" Value=\"2\"", p)});
                break;
            default:
                break;
        }
    }

    std::uint64_t target_;
};

// ---- command line -------------------------------------------------------------------------

struct Options {
    std::string shape;
    std::string output = "-";
    std::string dir;
    std::optional<std::uint64_t> size;
    std::uint64_t files = kDefaultTreeFiles;
    std::uint64_t seed = kDefaultSeed;
    bool stats = false;
};

int usage_error(const std::string& message) {
    std::fprintf(stderr, "hsfanim_generate: %s\nTry 'hsfanim_generate --help'.\n", message.c_str());
    return 2;
}

std::optional<std::uint64_t> parse_count(std::string_view s) {
    std::uint64_t v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
    return v;
}

// "10M", "200000000", "64Ki", "10MB".
std::optional<std::uint64_t> parse_size(std::string_view s) {
    std::size_t digits = 0;
    while (digits < s.size() && s[digits] >= '0' && s[digits] <= '9') ++digits;
    const std::optional<std::uint64_t> n = parse_count(s.substr(0, digits));
    if (!n) return std::nullopt;
    std::string_view suffix = s.substr(digits);
    if (suffix.size() > 1 && suffix.back() == 'B') suffix.remove_suffix(1);
    static constexpr std::array<std::pair<std::string_view, std::uint64_t>, 9> kSuffixes = {{
        {"", 1},
        {"k", 1000},
        {"K", 1000},
        {"M", 1000'000},
        {"G", 1000'000'000},
        {"Ki", 1024},
        {"Mi", 1024 * 1024},
        {"Gi", 1024 * 1024 * 1024},
        {"B", 1},
    }};
    for (const auto& [name, factor] : kSuffixes) {
        if (suffix == name) return *n * factor;
    }
    return std::nullopt;
}

std::optional<int> parse(int argc, char** argv, Options& o) {
    std::vector<std::string_view> positional;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        const auto value = [&](std::string_view name) -> std::optional<std::string_view> {
            if (a == name) {
                if (i + 1 >= argc) return std::nullopt;
                return std::string_view(argv[++i]);
            }
            return std::string_view(a.substr(name.size() + 1));  // --name=value
        };
        const auto is = [&](std::string_view name) {
            return a == name ||
                   (a.size() > name.size() && a.substr(0, name.size()) == name && a[name.size()] == '=');
        };
        if (a == "-h" || a == "--help") {
            std::fwrite(kUsage.data(), 1, kUsage.size(), stdout);
            return 0;
        } else if (a == "--stats") {
            o.stats = true;
        } else if (is("-o") || is("--output")) {
            const auto v = value(a.substr(0, 2) == "--" ? "--output" : "-o");
            if (!v || v->empty()) return usage_error("-o needs a file name");
            o.output = std::string(*v);
        } else if (is("--size")) {
            const auto v = value("--size");
            const auto n = v ? parse_size(*v) : std::nullopt;
            if (!n || *n == 0)
                return usage_error("--size needs a positive number of bytes (suffixes k M G Ki Mi Gi)");
            o.size = n;
        } else if (is("--files")) {
            const auto v = value("--files");
            const auto n = v ? parse_count(*v) : std::nullopt;
            if (!n || *n == 0) return usage_error("--files needs a positive number");
            o.files = *n;
        } else if (is("--seed")) {
            const auto v = value("--seed");
            const auto n = v ? parse_count(*v) : std::nullopt;
            if (!n) return usage_error("--seed needs a number");
            o.seed = *n;
        } else if (a.size() > 1 && a[0] == '-') {
            return usage_error(fmt::format("unknown option '{}'", a));
        } else {
            positional.push_back(a);
        }
    }
    if (positional.empty()) return usage_error("no shape given (keyframes, markup or tree)");
    o.shape = std::string(positional[0]);
    if (o.shape == "tree") {
        if (positional.size() != 2) return usage_error("tree needs one directory");
        o.dir = std::string(positional[1]);
    } else if (o.shape == "keyframes" || o.shape == "markup") {
        if (positional.size() != 1)
            return usage_error(fmt::format("unexpected argument '{}'", positional[1]));
    } else {
        return usage_error(fmt::format("unknown shape '{}' (keyframes, markup or tree)", o.shape));
    }
    return std::nullopt;
}

// ---- running the shapes -------------------------------------------------------------------

struct File {
    std::FILE* f = nullptr;
    bool owned = false;
    ~File() {
        if (owned && f != nullptr) std::fclose(f);
    }
    bool close() {
        const bool ok = !owned || std::fclose(f) == 0;
        f = nullptr;
        return ok;
    }
};

bool open_output(const std::string& path, File& file) {
    if (path == "-") {
        file.f = stdout;
        return true;
    }
    file.f = std::fopen(path.c_str(), "wb");
    file.owned = file.f != nullptr;
    if (file.f == nullptr) {
        std::fprintf(stderr, "hsfanim_generate: cannot write '%s': %s\n", path.c_str(), std::strerror(errno));
    }
    return file.f != nullptr;
}

int write_failed(const std::string& path) {
    std::fprintf(stderr, "hsfanim_generate: cannot write '%s': %s\n", path.c_str(), std::strerror(errno));
    return 3;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void report(const Options& o, std::uint64_t bytes, double seconds, const std::string& counts) {
    if (!o.stats) return;
    std::fprintf(stderr, "%s: %llu bytes in %.2f s (%.0f MB/s); %s\n", o.shape.c_str(),
                 static_cast<unsigned long long>(bytes), seconds,
                 seconds > 0 ? static_cast<double>(bytes) / 1e6 / seconds : 0.0, counts.c_str());
}

int run_document(const Options& o) {
    File file;
    if (!open_output(o.output, file)) return 3;
    Out out(file.f);
    const auto start = std::chrono::steady_clock::now();
    Writer::Stats s;
    if (o.shape == "keyframes") {
        KeyframesDocument doc(out, o.seed, o.size.value_or(kDefaultKeyframesSize), true);
        doc.run(o.seed);
        s = doc.stats();
    } else {
        MarkupDocument doc(out, o.seed, o.size.value_or(kDefaultMarkupSize));
        doc.run(o.seed);
        s = doc.stats();
    }
    const std::string counts =
        fmt::format("{} animations, {} interpolators, {} keys, {} sensors, {} target objects", s.animations,
                    s.interpolators, s.keys, s.sensors, s.target_objects);
    if (!out.finish() || !file.close()) return write_failed(o.output);
    report(o, out.size(), seconds_since(start), counts);
    return 0;
}

// N small documents, 16 to a directory, 16 directories to an area: the shape
// of an asset tree. Each file has its own seed derived from the tree's, so a
// file does not change when --files does.
int run_tree(const Options& o) {
    namespace fs = std::filesystem;
    const auto start = std::chrono::steady_clock::now();
    std::uint64_t total = 0;
    Rng sizes(o.seed);
    for (std::uint64_t i = 0; i < o.files; ++i) {
        const fs::path dir =
            fs::path(o.dir) / fmt::format("area_{:02}", i / 256) / fmt::format("group_{:02}", (i / 16) % 16);
        std::error_code ec;
        fs::create_directories(dir, ec);
        if (ec) {
            std::fprintf(stderr, "hsfanim_generate: cannot create '%s': %s\n", dir.string().c_str(),
                         ec.message().c_str());
            return 3;
        }
        const std::string path = (dir / fmt::format("scene_{:05}.xml", i)).string();
        File file;
        if (!open_output(path, file)) return 3;
        Out out(file.f);
        const std::uint64_t seed = o.seed * 1'000'003 + i;
        if (sizes.chance(0.5)) {
            MarkupDocument doc(out, seed, static_cast<std::uint64_t>(sizes.range(1500, 6000)));
            doc.run(seed);
        } else {
            KeyframesDocument doc(out, seed, static_cast<std::uint64_t>(sizes.range(3000, 12000)), false);
            doc.run(seed);
        }
        if (!out.finish() || !file.close()) return write_failed(path);
        total += out.size();
    }
    report(o, total, seconds_since(start), fmt::format("{} files", o.files));
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        Options o;
        if (const std::optional<int> done = parse(argc, argv, o)) return *done;
        return o.shape == "tree" ? run_tree(o) : run_document(o);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hsfanim_generate: %s\n", e.what());
        return 4;
    }
}
