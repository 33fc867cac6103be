// hsfanim_rig: the playback benchmark's input, a rig of N looping animations
// of three channels each (position, rotation, scale), as a character or a
// crowd exports it; hsfanim_bench plays it compiled (tests/bench/run).
//
//   hsfanim_rig [--animations N] [--keys K] [--ends] [-o FILE|-]
//
// Every animation has its own target and its own Timeline of K ticks (steps
// of 2 to 4 ticks at 30 ticks per second), and Loop="1", so that forward
// playback never runs out of keys. Keys are linear for position and scale and
// slerped unit quaternions for rotation, values a smooth walk from a fixed
// seed: the same request gives the same bytes. The document lints clean.
//
// --ends writes instead N animations of one position channel that each play
// once and end at a tick of their own (animation a at tick a + 1), so that
// one call over them all holds N events (reliability.md §7 B.7).
#include <fmt/format.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

namespace {

constexpr std::string_view kUsage =
    "Usage: hsfanim_rig [--animations N] [--keys K] [--ends] [-o FILE]\n"
    "\n"
    "Writes an HSF animation document of N looping animations (default 10000),\n"
    "each with K keys (default 50) on a position, a rotation and a scale channel.\n"
    "\n"
    "Options:\n"
    "  -h, --help          show this help and exit\n"
    "  -o, --output FILE   write to FILE (default, or '-': standard output)\n"
    "      --animations N  number of animations (targets), each of three channels\n"
    "      --keys K        keys per channel, at least 2\n"
    "      --ends          instead, N animations of one position channel that\n"
    "                      play once, animation a ending at tick a + 1\n"
    "\n"
    "Exit status: 0 written, 2 usage error, 3 the output could not be written.\n";

// splitmix64: a fixed sequence on every platform.
class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    // Uniform in [-1, 1), from 24 bits: exact in a double.
    double symmetric() { return static_cast<double>(next() >> 40) / 8388608.0 - 1.0; }

private:
    std::uint64_t state_;
};

void write_rig(std::string& out, unsigned animations, unsigned keys) {
    Random rng(1);
    out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Animdef TicksPerSecond=\"30\">\n";
    for (unsigned a = 0; a < animations; ++a) {
        out += fmt::format("  <Animation Name=\"bone{}\" Target=\"SPATH:MODEL/rig/bone{}\" Loop=\"1\">\n    <Timeline>", a, a);
        std::uint64_t tick = 0;
        for (unsigned k = 0; k < keys; ++k) {
            out += fmt::format("{}{}", k == 0 ? "" : " ", tick);
            tick += 2 + rng.next() % 3;
        }
        out += "</Timeline>\n    <PosInterpolator>";
        double p[3] = {rng.symmetric() * 10, rng.symmetric() * 10, rng.symmetric() * 10};
        for (unsigned k = 0; k < keys; ++k) {
            for (double& c : p) c += rng.symmetric() * 0.1;
            out += fmt::format("{}[{:.3f} {:.3f} {:.3f}]", k == 0 ? "" : " ", p[0], p[1], p[2]);
        }
        out += "</PosInterpolator>\n    <QuatRotInterpolator>";
        double q[4] = {rng.symmetric(), rng.symmetric(), rng.symmetric(), 2};
        for (unsigned k = 0; k < keys; ++k) {
            for (double& c : q) c += rng.symmetric() * 0.05;
            const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            for (double& c : q) c /= n;
            out += fmt::format("{}[{:.6f} {:.6f} {:.6f} {:.6f}]", k == 0 ? "" : " ", q[0], q[1], q[2], q[3]);
        }
        out += "</QuatRotInterpolator>\n    <ScaleInterpolator>";
        double s = 1;
        for (unsigned k = 0; k < keys; ++k) {
            s = std::fmin(1.5, std::fmax(0.5, s + rng.symmetric() * 0.02));
            out += fmt::format("{}[{:.3f} {:.3f} {:.3f}]", k == 0 ? "" : " ", s, s, s);
        }
        out += "</ScaleInterpolator>\n  </Animation>\n";
    }
    out += "</Animdef>\n";
}

void write_ends(std::string& out, unsigned animations) {
    out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Animdef TicksPerSecond=\"30\">\n";
    for (unsigned a = 0; a < animations; ++a) {
        out += fmt::format(
            "  <Animation Name=\"end{}\" Target=\"SPATH:MODEL/rig/end{}\"><Timeline>0 {}</Timeline>"
            "<PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator></Animation>\n",
            a, a, a + 1);
    }
    out += "</Animdef>\n";
}

int usage_error(const std::string& message) {
    std::fprintf(stderr, "hsfanim_rig: %s\nTry 'hsfanim_rig --help'.\n", message.c_str());
    return 2;
}

bool parse_count(std::string_view text, unsigned& out) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

int main(int argc, char** argv) {
    unsigned animations = 10000, keys = 50;
    bool ends = false;
    std::string output = "-";
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        const bool last = i + 1 == argc;
        if (a == "-h" || a == "--help") {
            std::fwrite(kUsage.data(), 1, kUsage.size(), stdout);
            return 0;
        } else if ((a == "-o" || a == "--output") && !last) {
            output = argv[++i];
        } else if (a == "--animations" && !last) {
            if (!parse_count(argv[++i], animations) || animations == 0)
                return usage_error("--animations needs a positive number");
        } else if (a == "--ends") {
            ends = true;
        } else if (a == "--keys" && !last) {
            if (!parse_count(argv[++i], keys) || keys < 2) return usage_error("--keys needs a number of at least 2");
        } else {
            return usage_error(fmt::format("unexpected argument '{}'", a));
        }
    }
    std::string out;
    if (ends) {
        write_ends(out, animations);
    } else {
        write_rig(out, animations, keys);
    }
    std::FILE* f = output == "-" ? stdout : std::fopen(output.c_str(), "wb");
    if (f == nullptr) {
        std::fprintf(stderr, "hsfanim_rig: cannot write %s: %s\n", output.c_str(), std::strerror(errno));
        return 3;
    }
    const bool written = std::fwrite(out.data(), 1, out.size(), f) == out.size();
    if ((f != stdout ? std::fclose(f) : std::fflush(f)) != 0 || !written) {
        std::fprintf(stderr, "hsfanim_rig: cannot write %s\n", output.c_str());
        return 3;
    }
    return 0;
}
