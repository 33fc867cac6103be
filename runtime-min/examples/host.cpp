// The whole embedding of runtime-min: open a .hsfa, create a player, advance
// frames, read transforms, handle the actions meant for the host.
//   hsfanim_rt_host FILE.hsfa [SECONDS]
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/rt/player.h"
#include "hsfanim/rt/program.h"

namespace {

// Called as each action runs: a real host shows the text, loads the file ...
void on_action(const hsfanim::rt::HostAction& a, void* /*user*/) {
    std::printf("action %s target='%s' value='%s' at tick %g\n", a.type_name, a.target_text, a.value, a.tick);
}

std::vector<std::uint8_t> read_file(const char* path) {
    std::vector<std::uint8_t> bytes;
    std::FILE* f = std::fopen(path, "rb");
    if (f == nullptr) return bytes;
    std::uint8_t chunk[65536];
    std::size_t n = 0;
    while ((n = std::fread(chunk, 1, sizeof chunk, f)) > 0) bytes.insert(bytes.end(), chunk, chunk + n);
    std::fclose(f);
    return bytes;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s FILE.hsfa [SECONDS]\n", argv[0]);
        return 2;
    }
    const std::vector<std::uint8_t> bytes = read_file(argv[1]);  // must outlive the program
    hsfanim::rt::Error error;
    auto program = hsfanim::rt::Program::open(bytes.data(), bytes.size(), &error);
    if (!program) {
        std::fprintf(stderr, "%s: %s [%s]\n", argv[1], error.message, hsfanim::rt::to_string(error.code));
        return 1;
    }
    auto player = hsfanim::rt::Player::create(*program);  // all allocation happens here
    if (!player) return 4;
    player->set_action_callback(on_action, nullptr);

    const double seconds = argc > 2 ? std::atof(argv[2]) : 2.0;
    const double frame = 1.0 / 60;  // a 60 Hz render loop
    for (double t = 0; t < seconds; t += frame) {
        // Input first: `changed` tells what the LAST call changed, and the frame's is advance.
        if (t == 0 && program->target_count() > 0) player->post(hsfanim::rt::InputEvent::click, 0);
        player->advance(frame);
        for (std::uint32_t i = 0; i < player->target_count(); ++i) {
            const hsfanim::rt::TargetState& s = player->target(i);
            if ((s.changed & hsfanim::rt::changed_matrix) == 0) continue;
            char path[256];
            program->target_path(i, path, sizeof path);
            // A real host sets the segment's modelling matrix to s.matrix here.
            std::printf("%6.3f s %s translation %g %g %g rotation %g %g %g %g\n", t + frame, path,
                        double{s.translation.x}, double{s.translation.y}, double{s.translation.z},
                        double{s.rotation.x}, double{s.rotation.y}, double{s.rotation.z}, double{s.rotation.w});
        }
        player->clear_actions();  // the callback has seen them
    }
    return 0;
}
