// Out of memory fails closed (issue 5, reliability.md §7 A.12): `hsfanim lint`
// and `hsfanim compile` are run in this process, through the tool's own
// run_lint / run_compile (front end, atomic output and all) and main's
// exception handling, once for every allocation they make: run N fails the
// N-th allocation (failing_allocator.h), for N = 1, 2, ... until a run
// completes with no failure injected, once failing the N-th allocation only
// ("fail once") and, for the first file, once every allocation from the N-th
// on ("fail from N on"). Those loops run twice per command and file: over operator new (our code, the standard library, fmt), in this
// process, so that LeakSanitizer sees every run of the sanitizer build; and
// over libxml2's allocations, each run in a child process, because libxml2
// 2.9.14 itself crashes after some failed allocations (reliability.md §1.5).
//
// Every run must either end exactly as the un-injected run (same exit status,
// same stdout and stderr, same output bytes) or fail closed: exit 4 with an
// INTERNAL_ERROR diagnostic, no output file and no temporary file left; and
// after a failed libxml2 allocation, never exit 0 (2.9.14 sometimes carries
// on silently). No crash is allowed, except a SIGSEGV/SIGBUS whose faulting
// instruction is inside libxml2, or inside libc or ASan's runtime called from
// libxml2 (its xmlSchemaFreeValidCtxt frees a garbage pointer once
// allocations keep failing): those are upstream bugs, printed, counted and
// not gated (the design's rule for them).
//
//   hostile_oom WORKDIR FILE.xml ...
//
// Runs per file and command (Debug, libxml2 2.9.14): each of the four files
// in CMakeLists.txt (0.4-1 KB) needs 100-160 N over operator new for lint and
// 200-300 for compile, and 51-99 N over libxml2, of which 18-23 crash inside
// libxml2 failing once and 13 failing from N on (the first file only); the
// whole test takes about 10 CPU-seconds (Debug).
#include <dlfcn.h>
#include <execinfo.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <ucontext.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.h"
#include "failing_allocator.h"

namespace {

namespace fs = std::filesystem;
using Command = int (*)(int, char**);

// Which allocations fail: of which kind, the N-th only or every one from it on.
struct Fault {
    oom::Kind kind;
    oom::Mode mode;
};

// A loop stops here: far above what a small file needs.
constexpr long kMaxRuns = 50000;

// What one invocation of the tool left behind.
struct Outcome {
    int status = 0;
    oom::Count count;
    std::string crash;                  // set when a child died of a signal: where
    bool crash_in_libxml = false;
    std::string out, err;
    std::optional<std::string> output;  // the output file, when there is one
    std::vector<std::string> strays;    // other files in the output directory
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Points file descriptor `fd` at `file` until the object dies.
class Redirect {
public:
    Redirect(int fd, const fs::path& file) : fd_(fd), saved_(::dup(fd)) {
        const int f = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        ::dup2(f, fd_);
        ::close(f);
    }
    ~Redirect() {
        ::dup2(saved_, fd_);
        ::close(saved_);
    }
    Redirect(const Redirect&) = delete;
    Redirect& operator=(const Redirect&) = delete;

private:
    int fd_;
    int saved_;
};

// main.cpp's handling of what escapes a subcommand.
int invoke(Command command, int argc, char** argv) {
    try {
        return command(argc, argv);
    } catch (const std::bad_alloc&) {
        std::cerr << "hsfanim: error: out of memory [INTERNAL_ERROR]\n";
    } catch (const std::exception& e) {
        std::cerr << "hsfanim: error: internal error: " << e.what() << " [INTERNAL_ERROR]\n";
    }
    return hsfanim::tool::exit_internal;
}

// In a child: where a fatal signal struck, written to this pipe.
int g_crash_pipe = -1;

// The C library and the sanitizer runtimes, whose malloc and free a bad
// pointer faults inside (ASan's free reads the chunk header first).
bool allocator_runtime(const char* module) {
    return std::strstr(module, "/libc.so") != nullptr || std::strstr(module, "/libasan.so") != nullptr;
}

const char* module_of(const void* pc) {
    Dl_info info{};
    return pc != nullptr && ::dladdr(pc, &info) != 0 && info.dli_fname != nullptr ? info.dli_fname : "?";
}

// "Segmentation fault in /lib/.../libxml2.so.2", or, when the fault is inside
// the C library or ASan's runtime (free() of a pointer libxml2 left
// dangling), "... in libc.so.6 called from libxml2.so.2": the first caller
// outside them (and outside our libxml2 allocation hook, when the fault is
// inside it), found by unwinding from the faulting frame, is the one whose
// state was bad.
void on_fatal_signal(int sig, siginfo_t*, void* context) {
    const void* pc = nullptr;
#if defined(__x86_64__)
    pc = reinterpret_cast<const void*>(static_cast<ucontext_t*>(context)->uc_mcontext.gregs[REG_RIP]);
#elif defined(__aarch64__)
    pc = reinterpret_cast<const void*>(static_cast<ucontext_t*>(context)->uc_mcontext.pc);
#else
    (void)context;
#endif
    const char* where = module_of(pc);
    const char* caller = nullptr;
    if (allocator_runtime(where)) {
        void* frames[64];
        const int n = ::backtrace(frames, 64);
        int i = 0;
        while (i < n && frames[i] != pc) ++i;  // the faulting frame, below the handler's
        bool hook = oom::in_libxml_hook();
        for (++i; i < n; ++i) {
            const char* m = module_of(frames[i]);
            if (allocator_runtime(m)) continue;
            Dl_info self{};
            if (hook && ::dladdr(reinterpret_cast<const void*>(&on_fatal_signal), &self) != 0 &&
                std::strcmp(m, self.dli_fname) == 0) {
                hook = false;  // the hook's own frame (our executable)
                continue;
            }
            caller = m;
            break;
        }
    }
    const char* what = ::strsignal(sig);
    (void)!::write(g_crash_pipe, "C", 1);
    (void)!::write(g_crash_pipe, what, std::strlen(what));
    (void)!::write(g_crash_pipe, " in ", 4);
    (void)!::write(g_crash_pipe, where, std::strlen(where));
    if (caller != nullptr) {
        (void)!::write(g_crash_pipe, " called from ", 13);
        (void)!::write(g_crash_pipe, caller, std::strlen(caller));
    }
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

class Harness {
public:
    explicit Harness(fs::path work) : work_(std::move(work)), out_dir_(work_ / "out") {
        fs::create_directories(out_dir_);
    }

    // Runs `args` (argv[1] is the subcommand) with the n-th allocation of
    // `f.kind` failing (and with Mode::from every later one; n = 0: none), as
    // main() would; in a child process when `isolated`.
    Outcome run(Command command, const std::vector<std::string>& args, Fault f, long n, bool isolated) {
        fs::remove_all(out_dir_);
        fs::create_directories(out_dir_);
        Outcome o = isolated ? execute_in_child(command, args, f, n) : execute(command, args, f, n);
        o.out = slurp(work_ / "stdout");
        o.err = slurp(work_ / "stderr");
        for (const fs::directory_entry& e : fs::directory_iterator(out_dir_)) {
            if (e.path().filename() == output_name) {
                o.output = slurp(e.path());
            } else {
                o.strays.push_back(e.path().filename().string());
            }
        }
        return o;
    }

    std::string output_path() const { return (out_dir_ / output_name).string(); }

    static constexpr const char* output_name = "out.hsfa";

private:
    Outcome execute(Command command, const std::vector<std::string>& args, Fault f, long n) {
        std::vector<std::string> copy = args;
        std::vector<char*> argv;
        for (std::string& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        Outcome o;
        std::fflush(stdout);
        std::fflush(stderr);
        {
            Redirect out(STDOUT_FILENO, work_ / "stdout");
            Redirect err(STDERR_FILENO, work_ / "stderr");
            oom::arm(f.kind, n, f.mode);
            o.status = invoke(command, static_cast<int>(argv.size() - 1), argv.data());
            o.count = oom::disarm();
            std::cout.flush();
            std::fflush(stdout);
            std::fflush(stderr);
        }
        std::cout.clear();
        std::cerr.clear();
        return o;
    }

    Outcome execute_in_child(Command command, const std::vector<std::string>& args, Fault f, long n) {
        int fds[2];
        if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
        std::fflush(stdout);
        std::fflush(stderr);
        const pid_t pid = ::fork();
        if (pid < 0) throw std::runtime_error("fork failed");
        if (pid == 0) {
            ::close(fds[0]);
            g_crash_pipe = fds[1];
            struct sigaction sa {};
            sa.sa_sigaction = &on_fatal_signal;
            sa.sa_flags = SA_SIGINFO;
            for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::sigaction(sig, &sa, nullptr);
            void* warm[1];
            (void)::backtrace(warm, 1);  // loads the unwinder now, not in the handler
            const Outcome o = execute(command, args, f, n);
            const long report[3] = {o.status, o.count.allocations, o.count.failed ? 1 : 0};
            (void)!::write(fds[1], "R", 1);
            (void)!::write(fds[1], report, sizeof report);
            ::_exit(0);  // no destructors, no exit-time leak check: the parent's is the one that counts
        }
        ::close(fds[1]);
        std::string message;
        char buf[512];
        for (ssize_t got; (got = ::read(fds[0], buf, sizeof buf)) != 0;) {
            if (got < 0) {
                if (errno == EINTR) continue;
                break;
            }
            message.append(buf, static_cast<std::size_t>(got));
        }
        ::close(fds[0]);
        int wstatus = 0;
        while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
        }
        Outcome o;
        long report[3] = {0, 0, 0};
        if (WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0 && message.size() == 1 + sizeof report &&
            message[0] == 'R') {
            std::memcpy(report, message.data() + 1, sizeof report);
            o.status = static_cast<int>(report[0]);
            o.count.allocations = report[1];
            o.count.failed = report[2] != 0;
            return o;
        }
        o.count.failed = true;  // it died: at least the run did not complete
        o.crash = message.size() > 1 && message[0] == 'C' ? message.substr(1)
                  : WIFSIGNALED(wstatus)                   ? std::string(::strsignal(WTERMSIG(wstatus)))
                                                           : "exit " + std::to_string(WEXITSTATUS(wstatus));
        const bool memory_fault = o.crash.starts_with(::strsignal(SIGSEGV)) || o.crash.starts_with(::strsignal(SIGBUS));
        // In libxml2, or in libc called from libxml2 (on_fatal_signal).
        const std::size_t libxml = o.crash.find("/libxml2.so");
        o.crash_in_libxml = memory_fault && libxml != std::string::npos &&
                            (o.crash.find(" called from ") == std::string::npos ||
                             libxml > o.crash.find(" called from "));
        return o;
    }

    fs::path work_;
    fs::path out_dir_;
};

// "new" and "libxml2" fail once, "new+" and "libxml2+" from N on.
const char* kind_name(Fault f) {
    if (f.kind == oom::Kind::libxml) return f.mode == oom::Mode::once ? "libxml2" : "libxml2+";
    return f.mode == oom::Mode::once ? "new" : "new+";
}

int g_bugs = 0;
int g_upstream = 0;

void bug(const std::string& what, Fault kind, long n, const Outcome& o) {
    ++g_bugs;
    std::printf("  BUG at %s N=%ld: %s; exit %d\n", kind_name(kind), n, what.c_str(), o.status);
    if (g_bugs <= 20) std::printf("    stdout: %s\n    stderr: %s\n", o.out.c_str(), o.err.c_str());
}

// The loop over N for one command on one file and one kind of allocation.
void sweep(Harness& h, const char* label, Command command, const std::vector<std::string>& args, Fault kind) {
    const bool isolated = kind.kind == oom::Kind::libxml;
    (void)h.run(command, args, kind, 0, false);  // first use: compiles the schema, fills caches
    const Outcome base = h.run(command, args, kind, 0, false);
    long closed = 0, absorbed = 0, crashes = 0, n = 1;
    for (; n <= kMaxRuns; ++n) {
        const Outcome o = h.run(command, args, kind, n, isolated);
        if (!o.crash.empty()) {
            ++crashes;
            if (o.crash_in_libxml) {
                ++g_upstream;
                std::printf("  upstream: %s N=%ld: %s\n", kind_name(kind), n, o.crash.c_str());
            } else {
                bug("crashed: " + o.crash, kind, n, o);
            }
            continue;
        }
        const bool same = o.status == base.status && o.out == base.out && o.err == base.err &&
                          o.output == base.output && o.strays.empty();
        if (!o.count.failed) {
            if (!same) bug("a run with no failure injected differs from the first run", kind, n, o);
            break;
        }
        if (!o.strays.empty()) bug("a file was left beside the output: " + o.strays.front(), kind, n, o);
        if (same) {
            // The failure was absorbed (e.g. a nothrow new in std::stable_sort
            // falls back to sorting in place) with the same result; libxml2,
            // though, cannot be trusted to have absorbed one.
            if (kind.kind == oom::Kind::libxml && o.status == hsfanim::tool::exit_ok) {
                bug("exit 0 after a libxml2 allocation failed", kind, n, o);
            }
            ++absorbed;
        } else if (o.status == hsfanim::tool::exit_internal) {
            if (o.output) bug("an output file was written", kind, n, o);
            if (o.err.find("INTERNAL_ERROR") == std::string::npos &&
                o.out.find("INTERNAL_ERROR") == std::string::npos) {
                bug("exit 4 without an INTERNAL_ERROR diagnostic", kind, n, o);
            }
            ++closed;
        } else {
            bug("a result other than the un-injected one, and not an internal error", kind, n, o);
        }
    }
    if (n > kMaxRuns) {
        ++g_bugs;
        std::printf("  BUG: still failing allocations after %ld runs\n", kMaxRuns);
    }
    std::printf("%-7s %-8s %-45s exit %d, %5ld allocations: %5ld failed closed, %4ld absorbed, %ld crashed\n",
                label, kind_name(kind), fs::path(args.back()).filename().c_str(), base.status,
                base.count.allocations, closed, absorbed, crashes);
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: hostile_oom WORKDIR FILE.xml ...\n");
        return 2;
    }
    oom::install_libxml_hooks();  // before anything initialises libxml2
    Harness h(argv[1]);
    for (int i = 2; i < argc; ++i) {
        const std::string file = argv[i];
        for (const oom::Kind kind : {oom::Kind::operator_new, oom::Kind::libxml}) {
            for (const oom::Mode mode : {oom::Mode::once, oom::Mode::from}) {
                // "From N on" over the first file only: it reaches the same
                // failure paths sooner, and CI runs this under ASan too.
                if (mode == oom::Mode::from && i > 2) continue;
                const Fault f{kind, mode};
                sweep(h, "lint", hsfanim::tool::run_lint, {"hsfanim", "lint", "-j1", file}, f);
                sweep(h, "compile", hsfanim::tool::run_compile,
                      {"hsfanim", "compile", "-j1", "-o", h.output_path(), file}, f);
            }
        }
    }
    if (g_upstream > 0) std::printf("%d crash(es) inside libxml2 (upstream, not gated)\n", g_upstream);
    if (g_bugs > 0) {
        std::printf("%d bug(s)\n", g_bugs);
        return 1;
    }
    return 0;
}
