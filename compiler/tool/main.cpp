// hsfanim: the one program; argv[1] chooses the subcommand.
#include <iostream>
#include <new>
#include <string_view>

#include "commands.h"
#include "hsfanim/version.h"

namespace {

constexpr const char* kHelp =
    "Usage: hsfanim COMMAND [OPTIONS] ...\n"
    "\n"
    "The toolchain for HSF animation XML (the Animdef format of HOOPS).\n"
    "\n"
    "Commands:\n"
    "  lint       check animation files and report problems\n"
    "  compile    check animation files and compile them to .hsfa binaries\n"
    "  dump       print a compiled .hsfa file as JSON\n"
    "  decompile  write a compiled .hsfa file back as animation XML\n"
    "  play       play an animation and print its state per tick\n"
    "  migrate    rewrite files written by HOOPS as well-formed animation XML\n"
    "  plot       draw the channels of an animation over time as an SVG picture\n"
    "  explain    tell what a diagnostic code means\n"
    "\n"
    "'hsfanim COMMAND --help' describes a command; 'man hsfanim' the whole tool.\n"
    "\n"
    "Options:\n"
    "  -h, --help      show this help and exit\n"
    "      --version   print the version and exit\n"
    "\n"
    "Exit status: 0 ok, 1 errors in the input, 2 usage error, 3 I/O error,\n"
    "4 internal error.\n";

struct Command {
    std::string_view name;
    int (*run)(int, char**);
};

constexpr Command kCommands[] = {
    {"lint", hsfanim::tool::run_lint},
    {"compile", hsfanim::tool::run_compile},
    {"dump", hsfanim::tool::run_dump},
    {"decompile", hsfanim::tool::run_decompile},
    {"play", hsfanim::tool::run_play},
    {"migrate", hsfanim::tool::run_migrate},
    {"plot", hsfanim::tool::run_plot},
    {"explain", hsfanim::tool::run_explain},
};

}  // namespace

int main(int argc, char** argv) {
    using namespace hsfanim::tool;
    if (argc < 2) {
        std::cerr << kHelp;
        return exit_usage;
    }
    const std::string_view cmd = argv[1];
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
        std::cout << kHelp;
        return exit_ok;
    }
    if (cmd == "--version") {
        std::cout << "hsfanim " << HSFANIM_VERSION << '\n';
        return exit_ok;
    }
    for (const Command& c : kCommands) {
        if (c.name != cmd) continue;
        try {
            return c.run(argc, argv);
        } catch (const std::bad_alloc&) {
            std::cerr << "hsfanim: error: out of memory [INTERNAL_ERROR]\n";
        } catch (const std::exception& e) {
            std::cerr << "hsfanim: error: internal error: " << e.what() << " [INTERNAL_ERROR]\n";
        }
        return exit_internal;
    }
    std::cerr << "hsfanim: unknown command '" << cmd << "'\nTry 'hsfanim --help'.\n";
    return exit_usage;
}
