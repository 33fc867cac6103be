// The subcommands of the one `hsfanim` program. Each takes the whole argv
// (argv[1] is the subcommand's name) and returns the exit status.
#pragma once

namespace hsfanim::tool {

/// Exit statuses, documented in every --help and man page.
enum Exit : int {
    exit_ok = 0,        // no errors
    exit_input = 1,     // errors in the input
    exit_usage = 2,     // bad command line
    exit_io = 3,        // an input could not be read or an output written
    exit_internal = 4,  // a bug or resource failure inside hsfanim
};

int run_lint(int argc, char** argv);
int run_explain(int argc, char** argv);
int run_compile(int argc, char** argv);
int run_dump(int argc, char** argv);
int run_decompile(int argc, char** argv);
int run_play(int argc, char** argv);
int run_migrate(int argc, char** argv);
int run_plot(int argc, char** argv);

}  // namespace hsfanim::tool
