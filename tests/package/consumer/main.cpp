// Opens the animation compiled at build time and prints the door's position
// at a few ticks: what the package test compares.
#include <hsfanim/rt/player.h>
#include <hsfanim/rt/program.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

int main() {
    std::ifstream in(DOOR_HSFA, std::ios::binary);
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    hsfanim::rt::Error error;
    const auto program = hsfanim::rt::Program::open(bytes.data(), bytes.size(), &error);
    if (!program) {
        std::fprintf(stderr, "%s\n", error.message);
        return 1;
    }
    auto player = hsfanim::rt::Player::create(*program);
    if (!player) return 1;
    for (int tick = 0; tick <= 10; tick += 5) {
        player->seek(tick);
        std::printf("tick %d x %g\n", tick, static_cast<double>(player->target(0).translation.x));
    }
    return 0;
}
