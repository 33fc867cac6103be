// Hostile XML through `hsfanim lint` (reliability.md §7 A, for lint).
//
//   hostile_lint HSFANIM WORKDIR GROUP [--strace PATH] [--sanitized] [--unoptimized]
//
// Each group generates its inputs under WORKDIR/GROUP (big and hostile files
// are made at test time, never committed), runs hsfanim on each as a child
// process and checks exit status, diagnostic codes and lines, wall time and
// peak RSS, against the bars of reliability.md §7. The figures are printed
// for every case:
//
//   case                         exit  wall ms  CPU ms  RSS KiB  bytes
//
// Timing is the best of three runs (the bars judge CPU time; wall time is shown too), so a busy machine does
// not fail a bar that the program meets; RSS is the worst of them (wait4's ru_maxrss, which also counts this
// small driver's pages at exec: an upper bound).
//
// A case marked KNOWN_BUG documents a product bug the test found: it is an
// expected failure, and it fails the test once it passes (then it moves to the regressions group),
// so that it is then moved to its group.
#include <arpa/inet.h>
#include <fcntl.h>
#include <malloc.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <clocale>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string g_hsfanim;
fs::path g_work;
std::string g_strace;
int g_failures = 0;
// Sanitizer builds are slower and bigger; their bars are scaled (the release bars stay exact).
double g_time_scale = 1;
long g_rss_scale = 1;
int g_runs = 3;            // per case; 1 in sanitizer builds, where the bars are loose anyway
constexpr int kSkip = 77;  // ctest SKIP_RETURN_CODE

void fail(const std::string& what) {
    std::printf("FAIL: %s\n", what.c_str());
    ++g_failures;
}

// ---- files ---------------------------------------------------------------------------------

void write_file(const fs::path& p, std::string_view bytes) {
    fs::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) {
        std::fprintf(stderr, "cannot write %s\n", p.c_str());
        std::exit(2);
    }
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string repeat(std::string_view s, std::size_t n) {
    std::string out;
    out.reserve(s.size() * n);
    for (std::size_t i = 0; i < n; ++i) out += s;
    return out;
}

// ---- running hsfanim -------------------------------------------------------------------------

struct Run {
    int status = -1;    // exit status, or 128 + signal
    std::string out;    // stdout and stderr, in that order
    double ms = 0;      // wall time
    double cpu_ms = 0;  // user + system time of the child: what the bars judge, as it hardly
                        // depends on what else the machine is doing
    long rss_kib = 0;
};

// Runs argv[0] with `env` added to the environment; stdin is /dev/null.
Run spawn(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
    int out_pipe[2];
    int err_pipe[2];
    if (pipe2(out_pipe, O_CLOEXEC) != 0 || pipe2(err_pipe, O_CLOEXEC) != 0) {
        std::perror("pipe");
        std::exit(2);
    }
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid < 0) {
        std::perror("fork");
        std::exit(2);
    }
    if (pid == 0) {
        const int null = open("/dev/null", O_RDONLY);
        dup2(null, 0);
        dup2(out_pipe[1], 1);
        dup2(err_pipe[1], 2);
        for (const std::string& e : env) putenv(const_cast<char*>(e.c_str()));
        std::vector<char*> argv;
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        _exit(127);
    }
    close(out_pipe[1]);
    close(err_pipe[1]);
    std::string out;
    std::string err;
    pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
    int open_fds = 2;
    char buf[1 << 16];
    while (open_fds > 0) {
        if (poll(fds, 2, -1) < 0) {
            if (errno == EINTR) continue;
            break;
        }
        for (int k = 0; k < 2; ++k) {
            if (fds[k].fd < 0 || fds[k].revents == 0) continue;
            const ssize_t n = read(fds[k].fd, buf, sizeof buf);
            if (n > 0) {
                (k == 0 ? out : err).append(buf, static_cast<std::size_t>(n));
            } else {
                close(fds[k].fd);
                fds[k].fd = -1;
                --open_fds;
            }
        }
    }
    int status = 0;
    rusage ru{};
    wait4(pid, &status, 0, &ru);
    Run r;
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    r.rss_kib = ru.ru_maxrss;
    const auto ms_of = [](const timeval& t) {
        return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_usec) / 1e3;
    };
    r.cpu_ms = ms_of(ru.ru_utime) + ms_of(ru.ru_stime);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = out + err;
    return r;
}

// Best-of-three time, worst-of-three RSS; the output of the first run.
Run measure(const std::vector<std::string>& args, const std::vector<std::string>& env = {},
            int runs = g_runs) {
    Run best = spawn(args, env);
    for (int i = 1; i < runs; ++i) {
        const Run r = spawn(args, env);
        best.ms = std::min(best.ms, r.ms);
        best.cpu_ms = std::min(best.cpu_ms, r.cpu_ms);
        best.rss_kib = std::max(best.rss_kib, r.rss_kib);
        if (r.status != best.status || r.out != best.out)
            fail("output differs between runs of the same input");
    }
    return best;
}

// ---- the loopback listener ---------------------------------------------------------------------

// Accepts (and counts) connections on 127.0.0.1; any connection is a failure.
class Listener {
public:
    Listener() {
        fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = 0;
        socklen_t len = sizeof a;
        if (fd_ < 0 || bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || listen(fd_, 16) != 0 ||
            getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
            std::perror("listener");
            std::exit(2);
        }
        port_ = ntohs(a.sin_port);
        thread_ = std::thread([this] { loop(); });
    }
    Listener(const Listener&) = delete;
    Listener& operator=(const Listener&) = delete;
    ~Listener() {
        stop_ = true;
        thread_.join();
        close(fd_);
    }
    [[nodiscard]] int port() const { return port_; }
    [[nodiscard]] int connections() const { return count_; }

private:
    void loop() {
        while (!stop_) {
            pollfd p{fd_, POLLIN, 0};
            if (poll(&p, 1, 20) > 0) {
                const int c = accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
                if (c >= 0) {
                    ++count_;
                    close(c);
                }
            }
        }
    }
    int fd_ = -1;
    int port_ = 0;
    std::atomic<bool> stop_{false};
    std::atomic<int> count_{0};
    std::thread thread_;
};

// ---- checks ------------------------------------------------------------------------------------

// Raw C0 (but TAB and LF), DEL, or a UTF-8 C1 control: bytes a terminal may execute.
std::optional<std::size_t> control_byte(std::string_view s) {
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if ((c < 0x20 && c != '\t' && c != '\n') || c == 0x7F) return i;
        if (c == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) <= 0x9F &&
            static_cast<unsigned char>(s[i + 1]) >= 0x80)
            return i;
    }
    return std::nullopt;
}

struct Case {
    Case(std::string name_, std::string bytes_, std::vector<std::string> args_ = {}, int exit_ = 1,
         std::vector<std::string> expect_ = {}, std::vector<std::string> forbid_ = {})
        : name(std::move(name_)),
          bytes(std::move(bytes_)),
          args(std::move(args_)),
          exit(exit_),
          expect(std::move(expect_)),
          forbid(std::move(forbid_)) {}

    std::string name;
    std::string bytes;              // written to WORKDIR/GROUP/NAME.xml, then released
    std::size_t size = 0;           // of the bytes
    std::vector<std::string> args;  // after `hsfanim lint --color=never`; the file comes last
    int exit = 1;
    std::vector<std::string> expect;  // substrings of the output; "{file}" is the input's path
    std::vector<std::string> forbid;  // substrings that must not occur
    double max_ms = 100;
    long max_rss_kib = 32 * 1024;
    bool known_bug = false;
    std::string note;  // for a known bug: what is wrong
};

std::string substitute(std::string s, const std::string& file) {
    for (std::size_t at; (at = s.find("{file}")) != std::string::npos;) s.replace(at, 6, file);
    return s;
}

// Returns true when the case passed.
bool run_case(const std::string& group, const Case& c, const std::string& file) {
    std::vector<std::string> args = {g_hsfanim, "lint", "--color=never"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    args.push_back(file);
    const int before = g_failures;
    const Run r = measure(args);
    std::printf("%-40s %4d %8.1f %8.1f %9ld %9zu%s\n", (group + "." + c.name).c_str(), r.status, r.ms,
                r.cpu_ms, r.rss_kib, c.size, c.known_bug ? "  KNOWN_BUG" : "");
    const auto problem = [&](const std::string& what) {
        fail(group + "." + c.name + ": " + what + "\n--- output (first 2000 bytes):\n" +
             r.out.substr(0, 2000));
    };
    if (r.status != c.exit)
        problem("exit " + std::to_string(r.status) + ", expected " + std::to_string(c.exit));
    for (const std::string& e : c.expect) {
        if (r.out.find(substitute(e, file)) == std::string::npos) problem("no '" + substitute(e, file) + "'");
    }
    for (const std::string& e : c.forbid) {
        if (r.out.find(substitute(e, file)) != std::string::npos)
            problem("has '" + substitute(e, file) + "'");
    }
    if (r.cpu_ms > c.max_ms * g_time_scale) {
        problem("took " + std::to_string(r.cpu_ms) + " ms of CPU, bar " +
                std::to_string(c.max_ms * g_time_scale));
    }
    if (r.rss_kib > c.max_rss_kib * g_rss_scale) problem("peak RSS " + std::to_string(r.rss_kib) + " KiB");
    if (auto at = control_byte(r.out)) problem("raw control byte at output offset " + std::to_string(*at));
    if (r.status >= 128) problem("killed by a signal");
    if (c.known_bug && g_failures > before)
        std::printf("  KNOWN_BUG %s: %s\n", c.name.c_str(), c.note.c_str());
    return g_failures == before;
}

// Runs the cases of a group. Known-bug cases are expected failures: the group
// passes when every ordinary case passes and every known bug still reproduces;
// a known-bug case that passes fails the group, so that the fixed case is moved
// to its group and checked from then on.
int run_group(const std::string& group, std::vector<Case> cases) {
    // Every input is written and its bytes released before the first run: a forked child's
    // ru_maxrss starts from this process's resident size.
    for (Case& c : cases) {
        write_file(g_work / group / (c.name + ".xml"), c.bytes);
        c.size = c.bytes.size();
        std::string().swap(c.bytes);
    }
    malloc_trim(0);
    std::printf("%-40s %4s %8s %8s %9s %9s\n", "case", "exit", "wall ms", "CPU ms", "RSS KiB", "bytes");
    const int failures_before = g_failures;
    int bugs_present = 0;
    int bugs_fixed = 0;
    int ordinary_failures = 0;
    for (const Case& c : cases) {
        const fs::path file = g_work / group / (c.name + ".xml");
        const bool ok = run_case(group, c, file.string());
        if (!ok && c.known_bug) ++bugs_present;
        if (!ok && !c.known_bug) ++ordinary_failures;
        if (ok && c.known_bug) {
            ++bugs_fixed;
            std::printf("FIXED: known bug %s no longer reproduces; make it an ordinary case\n",
                        c.name.c_str());
        }
    }
    std::printf("%zu cases, %d failed, %d known bugs present, %d fixed\n", cases.size(), ordinary_failures,
                bugs_present, bugs_fixed);
    // The FAIL lines printed for known bugs are expected; they must not fail the process.
    g_failures = failures_before + ordinary_failures + bugs_fixed;
    return ordinary_failures + bugs_fixed == 0 ? 0 : 1;
}

// A vector of moved cases: an initializer list would copy them, and keep its own copies of
// big inputs alive (and resident) until run_group returns.
template <class... C>
std::vector<Case> moved(C&&... c) {
    std::vector<Case> v;
    (v.push_back(std::forward<C>(c)), ...);
    return v;
}

// ---- inputs ------------------------------------------------------------------------------------

const std::string kDecl = "<?xml version=\"1.0\"?>\n";
const std::string kXsi = "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"";
const std::vector<std::string> kDoctype = {
    "{file}:2:1: error: DOCTYPE declarations are not allowed [XML_DOCTYPE]"};

Case doctype_case(std::string name, std::string subset_and_body) {
    Case c{std::move(name), kDecl + subset_and_body, {}, 1, kDoctype};
    c.forbid = {"SCHEMA_INVALID", "XML_MALFORMED"};  // stopped at the DOCTYPE, nothing after it
    return c;
}

std::string laughs(bool in_attribute) {
    std::string s = "<!DOCTYPE Animdef [\n <!ENTITY lol \"lol\">\n";
    for (int i = 1; i <= 9; ++i) {
        s += " <!ENTITY lol" + std::to_string(i) + " \"";
        for (int k = 0; k < 10; ++k) s += "&lol" + (i == 1 ? std::string() : std::to_string(i - 1)) + ";";
        s += "\">\n";
    }
    s += "]>\n";
    s += in_attribute ? "<Animdef Name=\"&lol9;\"/>\n" : "<Animdef>&lol9;</Animdef>\n";
    return s;
}

// One entity of `entity_bytes` referenced `refs` times: quadratic blow-up.
std::string quadratic(std::size_t entity_bytes, std::size_t refs, bool in_attribute) {
    std::string s = "<!DOCTYPE Animdef [<!ENTITY a \"" + std::string(entity_bytes, 'a') + "\">]>\n";
    const std::string body = repeat("&a;", refs);
    s += in_attribute ? "<Animdef Name=\"" + body + "\"/>\n" : "<Animdef>" + body + "</Animdef>\n";
    return s;
}

int group_xxe() {
    Listener listener;
    const std::string url = "http://127.0.0.1:" + std::to_string(listener.port());
    std::vector<Case> cases;
    cases.push_back(
        doctype_case("internal_entity", "<!DOCTYPE Animdef [<!ENTITY e \"x\">]>\n<Animdef Name=\"&e;\"/>\n"));
    cases.push_back(doctype_case("external_entity_file",
                                 "<!DOCTYPE Animdef [<!ENTITY e SYSTEM \"file:///etc/hostname\">]>\n"
                                 "<Animdef Name=\"a\">&e;</Animdef>\n"));
    cases.push_back(doctype_case("external_entity_http", "<!DOCTYPE Animdef [<!ENTITY e SYSTEM \"" + url +
                                                             "/ent\">]>\n<Animdef>&e;</Animdef>\n"));
    cases.push_back(doctype_case("external_parameter_entity", "<!DOCTYPE Animdef [<!ENTITY % p SYSTEM \"" +
                                                                  url + "/pe\"> %p;]>\n<Animdef/>\n"));
    cases.push_back(
        doctype_case("external_dtd_http", "<!DOCTYPE Animdef SYSTEM \"" + url + "/x.dtd\">\n<Animdef/>\n"));
    cases.push_back(doctype_case("external_dtd_file",
                                 "<!DOCTYPE Animdef SYSTEM \"file:///etc/hostname\">\n<Animdef/>\n"));
    // A PUBLIC id that /etc/xml/catalog resolves to a local file (XHTML is in the catalog on Debian).
    cases.push_back(doctype_case("public_id",
                                 "<!DOCTYPE Animdef PUBLIC \"-//W3C//DTD XHTML 1.0 Strict//EN\" "
                                 "\"http://www.w3.org/TR/xhtml1/DTD/xhtml1-strict.dtd\">\n<Animdef/>\n"));
    // Not a DOCTYPE: linted per the XSD, and nothing is fetched.
    Case xi{"xinclude",
            kDecl +
                "<Animdef xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n <xi:include "
                "href=\"file:///etc/hostname\"/>\n"
                " <xi:include href=\"" +
                url + "/inc\"/>\n</Animdef>\n",
            {},
            0,
            {"{file}:3:2: warning: unknown element 'xi:include' [UNKNOWN_ELEMENT]"}};
    cases.push_back(xi);
    Case sl{"xsi_schema_location",
            kDecl + "<Animdef " + kXsi + " xsi:schemaLocation=\"urn:x " + url + "/s.xsd\"/>\n",
            {},
            0,
            {},
            {"error:"}};
    cases.push_back(sl);
    Case nsl{"xsi_no_namespace_schema_location",
             kDecl + "<Animdef " + kXsi + " xsi:noNamespaceSchemaLocation=\"" + url + "/s.xsd\"/>\n",
             {},
             0,
             {},
             {"error:"}};
    cases.push_back(nsl);
    Case file{"file_attribute_url",
              kDecl + "<Animdef File=\"" + url + "/stage.hsf\" Name=\"a\"/>\n",
              {},
              0,
              {},
              {"error:"}};
    cases.push_back(file);
    Case file_path{
        "file_attribute_path", kDecl + "<Animdef File=\"/etc/hostname\"/>\n", {}, 0, {}, {"error:"}};
    cases.push_back(file_path);

    int rc = run_group("xxe", cases);
    if (listener.connections() != 0) {
        fail("the loopback listener accepted " + std::to_string(listener.connections()) + " connections");
        rc = 1;
    }
    std::printf("loopback listener on port %d: %d connections\n", listener.port(), listener.connections());
    return rc;
}

int group_entities() {
    std::vector<Case> cases;
    cases.push_back(doctype_case("billion_laughs", laughs(false)));
    cases.push_back(doctype_case("billion_laughs_attribute", laughs(true)));
    cases.push_back(doctype_case("quadratic_1gb_content", quadratic(50'000, 20'000, false)));
    cases.push_back(doctype_case("quadratic_1gb_attribute", quadratic(50'000, 20'000, true)));
    cases.push_back(doctype_case("quadratic_20mb", quadratic(10'000, 2'000, false)));
    std::string pe = "<!DOCTYPE Animdef [\n <!ENTITY % a \"<!ENTITY x 'xxxxxxxxxx'>\">\n";
    for (int i = 1; i <= 9; ++i) {
        pe += " <!ENTITY % a" + std::to_string(i) + " \"" +
              repeat("%a" + (i == 1 ? std::string() : std::to_string(i - 1)) + ";", 10) + "\">\n";
    }
    pe += " %a9;\n]>\n<Animdef/>\n";
    cases.push_back(doctype_case("parameter_entity_laughs", pe));
    return run_group("entities", cases);
}

int group_gzip() {
    // 47 M elements, 210 MB of XML, gzip-compressed (about 400 KB), named .xml.
    const std::string unit = "<a/><b/>\n";
    const std::size_t units = 210'000'000 / unit.size();
    z_stream z{};
    if (deflateInit2(&z, 9, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY) != Z_OK) return 2;
    std::string gz;
    const std::string head = kDecl + "<Animdef>\n";
    const std::string block = repeat(unit, 100'000);
    std::vector<unsigned char> out(1 << 16);
    const auto feed = [&](std::string_view in, int flush) {
        z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
        z.avail_in = static_cast<uInt>(in.size());
        do {
            z.next_out = out.data();
            z.avail_out = static_cast<uInt>(out.size());
            deflate(&z, flush);
            gz.append(reinterpret_cast<const char*>(out.data()), out.size() - z.avail_out);
        } while (z.avail_out == 0);
    };
    feed(head, Z_NO_FLUSH);
    for (std::size_t done = 0; done < units; done += 100'000) feed(block, Z_NO_FLUSH);
    feed("</Animdef>\n", Z_FINISH);
    const std::size_t raw = z.total_in;
    deflateEnd(&z);
    std::printf("gzip: %zu bytes of XML in %zu bytes\n", raw, gz.size());
    Case c{"gzip_210mb",
           gz,
           {},
           1,
           {"{file}: error: input is not XML text (gzip-compressed data) [IO_NOT_TEXT]"}};
    return run_group("gzip", moved(std::move(c)));
}

int group_depth() {
    std::string deep = kDecl + "<Animdef>";
    deep += repeat("<Animation>", 100'000);
    deep += repeat("</Animation>", 100'000);
    deep += "</Animdef>\n";
    Case c{"nesting_100000",
           std::move(deep),
           {},
           1,
           {"error: elements nested 65 deep; the limit is 64 [LIMIT_DEPTH]"}};
    c.forbid = {"XML_MALFORMED"};
    // Deep but not well-formed: refused at the limit, before the missing end tags matter.
    Case open{"nesting_100000_unclosed",
              kDecl + "<Animdef>" + repeat("<Animation>", 100'000),
              {},
              1,
              {"[LIMIT_DEPTH]"}};
    // The format's deepest nesting of Animations (reliability.md §7 A.4):
    // Animdef, k Animations and the innermost interpolator are k + 2 elements
    // deep, so 62 Animations are at the limit of 64, 63 one past it.
    const auto nested = [](int k) {
        std::string x = kDecl + "<Animdef TicksPerSecond=\"10\">";
        for (int i = 0; i < k; ++i) {
            x += "<Animation Name=\"a" + std::to_string(i) + "\"";
            if (i == 0) x += " Target=\"SPATH:MODEL/t\"";
            x += "><Timeline>0 10</Timeline>";
        }
        x += "<PosInterpolator Name=\"p\">[0 0 0] [1 1 1]</PosInterpolator>";
        x += repeat("</Animation>", static_cast<std::size_t>(k));
        return x + "</Animdef>\n";
    };
    Case at_limit{"animations_nested_62", nested(62), {}, 0, {}, {"error"}};
    Case past_limit{"animations_nested_63",
                    nested(63),
                    {},
                    1,
                    {"error: elements nested 65 deep; the limit is 64 [LIMIT_DEPTH]"}};
    return run_group("depth", moved(std::move(c), std::move(open), std::move(at_limit), std::move(past_limit)));
}

// One animation with n ticks and n position keys (about 27 bytes per tick and key).
std::string realistic_file(std::size_t n) {
    std::string big = kDecl +
                      "<Animdef Name=\"big\">\n<TargetObject Name=\"a\" Path=\"SPATH:a\"/>\n"
                      "<Animation Name=\"m\" Target=\"TOB:a\">\n<Timeline>";
    for (std::size_t i = 0; i < n; ++i) big += std::to_string(i) + (i % 16 == 15 ? "\n" : " ");
    big += "</Timeline>\n<PosInterpolator>";
    for (std::size_t i = 0; i < n; ++i) {
        big += "[l " + std::to_string(i % 100) + ".25 2.5 -3.75]" + (i % 8 == 7 ? "\n" : " ");
    }
    big += "</PosInterpolator>\n</Animation>\n</Animdef>\n";
    return big;
}

int group_size_cap() {
    const std::size_t cap = 1 << 20;
    std::string over = kDecl + "<Animdef>\n<!--";
    over += std::string(cap + 1 - over.size() - 4, 'x');
    over += "-->";
    over.resize(cap + 1, '\n');
    std::string at = over;
    at.resize(cap);
    at.replace(at.size() - 15, 15, "-->\n</Animdef>\n");
    Case c{
        "cap_plus_1",
        std::move(over),
        {"--max-file-size", std::to_string(cap)},
        1,
        {"{file}: error: file is 1048577 bytes, larger than the limit of 1048576 bytes [LIMIT_FILE_SIZE]"}};
    Case ok{"cap_exactly",      std::move(at), {"--max-file-size", std::to_string(cap)}, 0, {},
            {"LIMIT_FILE_SIZE"}};
    ok.max_ms = 1000;  // it is read and parsed
    // A realistic big file (reliability.md §7 A.5: < 3 s and < 600 MiB): one animation with
    // 300 000 ticks and keys, 8 MB.
    Case realistic{"realistic_8mb", realistic_file(300'000), {}, 0, {}, {"error:"}};
    realistic.max_ms = 3000;
    realistic.max_rss_kib = 600 * 1024;
    // Above 10 MB: libxml2 2.9.14 refuses a push parse handed more than XML_MAX_LOOKUP_LIMIT at
    // once ("Huge input lookup"), so the reader must feed it in chunks. 13 MB at a 16 MiB cap.
    Case big{"realistic_13mb_at_16mib_cap",
             realistic_file(500'000),
             {"--max-file-size", "16777216"},
             0,
             {},
             {"error:"}};
    big.max_ms = 3000;
    big.max_rss_kib = 600 * 1024;
    int rc = run_group("size_cap", moved(std::move(c), std::move(ok), std::move(realistic), std::move(big)));

    // RSS independent of size: a sparse 4 GiB file is refused by fstat before a byte is read.
    const fs::path sparse = g_work / "size_cap" / "sparse_4gib.xml";
    {
        const int fd = open(sparse.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (fd < 0 || ftruncate(fd, off_t{4} << 30) != 0) return 2;
        close(fd);
    }
    const Run r = measure({g_hsfanim, "lint", "--color=never", sparse.string()});
    std::printf("%-40s %4d %8.1f %8.1f %9ld %9s\n", "size_cap.sparse_4gib_default_cap", r.status, r.ms,
                r.cpu_ms, r.rss_kib, "4GiB");
    if (r.status != 1 || r.out.find("[LIMIT_FILE_SIZE]") == std::string::npos ||
        r.cpu_ms > 100 * g_time_scale || r.rss_kib > 32 * 1024 * g_rss_scale) {
        fail("sparse 4 GiB file not refused cleanly:\n" + r.out);
        rc = 1;
    }
    fs::remove(sparse);
    return rc;
}

int group_many_errors() {
    std::string s = kDecl + "<Animdef>\n";
    s += repeat("<Sensor Active=\"2\"/>\n", 200'000);
    s += "</Animdef>\n";
    Case c{
        "invalid_attributes_200000", s, {"--max-issues", "100"}, 1, {"[SCHEMA_INVALID]", "more not shown"}};
    c.max_ms = 2000;
    c.max_rss_kib = 600 * 1024;
    return run_group("many_errors", moved(std::move(c)));
}

int group_big_lines() {
    const std::string pad = repeat("\n", 70'001);  // the next line is 70003
    Case schema{"schema_error_line_70003",
                kDecl + "<Animdef>" + pad + "<Sensor Active=\"2\"/>\n</Animdef>\n",
                {},
                1,
                {"{file}:70003:", "[SCHEMA_INVALID]"},
                {":65535:"}};
    Case xml{"malformed_line_70003",
             kDecl + "<Animdef>" + pad + "<Sensor Active=2/>\n</Animdef>\n",
             {},
             1,
             {"{file}:70003:", "[XML_MALFORMED]"},
             {":65535:"}};
    Case sem{"semantic_error_line_70003",
             kDecl + "<Animdef>" + pad +
                 "<Animation Target=\"TOB:a\"><Timeline>0 10 5</Timeline></Animation>\n</Animdef>\n",
             {},
             1,
             {"{file}:70003:", "[TICK_NOT_INCREASING]"},
             {":65535:"}};
    return run_group("big_lines", {schema, xml, sem});
}

// Numeric corners (reliability.md §7 A.10): in a Vector3 attribute (Pivot), in keyframe
// content, and in xs:integer attributes; the outputs are compared across locales by `locale`.
std::vector<Case> number_cases() {
    const auto doc = [](const std::string& pivot, const std::string& keys, const std::string& delay) {
        return kDecl + "<Animdef>\n<TargetObject Name=\"a\" Path=\"SPATH:a\" Pivot=\"" + pivot + "\"/>\n" +
               "<Animation Name=\"m\" Target=\"TOB:a\" Delay=\"" + delay + "\">\n" +
               "<Timeline>0 10</Timeline>\n" + "<PosInterpolator>" + keys +
               "</PosInterpolator>\n</Animation>\n</Animdef>\n";
    };
    std::vector<Case> cases;
    const auto bad = [&](std::string name, std::string pivot, std::string keys, std::string delay,
                         std::vector<std::string> expect) {
        cases.push_back({std::move(name), doc(pivot, keys, delay), {}, 1, std::move(expect)});
    };
    const auto good = [&](std::string name, std::string pivot, std::string keys, std::string delay) {
        cases.push_back({std::move(name), doc(pivot, keys, delay), {}, 0, {}, {"error:"}});
    };
    for (const std::string v : {"NaN", "INF", "-INF", "1e400"}) {
        const std::string id = v[0] == '-' ? "minus_" + v.substr(1) : v;
        bad("key_" + id, "0 0 0", "[l 0 0 0] [l " + v + " 0 0]", "0",
            {"{file}:6:", "is not a valid number", "[NUMBER_INVALID]"});
        bad("pivot_" + id, v + " 0 0", "[l 0 0 0] [l 1 1 1]", "0", {"{file}:3:", "error:"});
    }
    good("minus_zero", "-0 -0.0 0", "[l -0 0 0] [l 1 1 1]", "-0");
    good("blank_padded", " 1.5 0 0 ", "[l 1.5 0 0] [l 1 1 1]", " 7 ");
    good("plus_and_leading_zeros", "+7 007 0", "[l +7 007 0] [l 1 1 1]", "+7");
    good("leading_zeros_integer", "0 0 0", "[l 0 0 0] [l 1 1 1]", "007");
    bad("integer_26_digits", "0 0 0", "[l 0 0 0] [l 1 1 1]", "12345678901234567890123456",
        {"{file}:4:", "error:"});
    bad("tick_2_pow_31", "0 0 0", "[l 0 0 0] [l 1 1 1]", "0", {});
    cases.back().bytes = doc("0 0 0", "[l 0 0 0] [l 1 1 1]", "0");
    cases.back().bytes.replace(cases.back().bytes.find("0 10"), 4, "0 2147483648");
    cases.back().expect = {"[TICK_RANGE]"};
    // 1e-400 is a finite double for XSD (it reads as 0): the same value as XSD's reading
    // (reliability.md §7 A.10). Once a known bug: from_chars reports underflow as out of range.
    Case tiny{"tiny_1e-400", doc("1e-400 0 0", "[l 1e-400 0 0] [l 1 1 1]", "0"), {}, 0, {}, {"error:"}};
    cases.push_back(tiny);
    return cases;
}

int group_numbers() {
    std::vector<Case> ordinary;
    for (Case& c : number_cases()) {
        if (!c.known_bug) ordinary.push_back(std::move(c));
    }
    return run_group("numbers", ordinary);
}

// Bugs these tests found: expected failures until fixed.
// Bugs these tests found, now fixed: ordinary cases that keep them fixed.
int group_regressions() {
    std::vector<Case> bugs;
    // "<!DOCTYPE" inside a comment before the real DOCTYPE: the diagnostic must still point at
    // line 2, where the declaration is.
    Case dc = doctype_case("doctype_after_comment_naming_it", "");
    dc.bytes = "<!-- no <!DOCTYPE here -->\n<!DOCTYPE Animdef>\n<Animdef/>\n";  // no XML declaration
    bugs.push_back(dc);
    // JSON and SARIF copy U+0080..U+009F raw (valid JSON, but C2 9B is CSI to a terminal that
    // shows the report); the text renderer escapes them.
    const std::string csi = "\xC2\x9B";
    for (const std::string format : {"json", "sarif"}) {
        Case c{"c1_in_attribute_" + format,
               kDecl + "<Animdef Name=\"" + csi + "[31m\">\n<Sensor Active=\"" + csi + "2\"/>\n</Animdef>\n",
               {"--format=" + format},
               1,
               {"SCHEMA_INVALID"}};
        bugs.push_back(c);
    }
    return run_group("regressions", std::move(bugs));
}

int group_locale() {
    const fs::path dir = g_work / "locale";
    std::vector<std::string> files;
    for (const Case& c : number_cases()) {
        const fs::path f = dir / "inputs" / (c.name + ".xml");
        write_file(f, c.bytes);
        files.push_back(f.string());
    }
    // A German locale (decimal comma) made here: a new machine has only C, C.utf8 and POSIX.
    const fs::path locpath = dir / "locales";
    fs::create_directories(locpath);
    const Run made = spawn({"/bin/sh", "-c",
                            "command -v localedef >/dev/null || exit 77; "
                            "localedef -i de_DE -f UTF-8 '" +
                                (locpath / "de_DE.UTF-8").string() +
                                "' 2>&1; "
                                "test -d '" +
                                (locpath / "de_DE.UTF-8").string() + "' || exit 77"});
    setenv("LOCPATH", locpath.c_str(), 1);
    const char* ok = made.status == 0 || made.status == 1 ? std::setlocale(LC_ALL, "de_DE.UTF-8") : nullptr;
    const std::string decimal = ok != nullptr ? std::localeconv()->decimal_point : "";
    std::setlocale(LC_ALL, "C");
    unsetenv("LOCPATH");
    if (ok == nullptr || decimal != ",") {
        std::printf("SKIP: cannot generate de_DE.UTF-8 (localedef missing or locales data absent):\n%s\n",
                    made.out.c_str());
        return kSkip;
    }
    for (const std::string_view format_name : {"text", "json", "sarif"}) {
        const std::string format(format_name);
        std::vector<std::string> args = {g_hsfanim, "lint", "--color=never", "--format=" + format, "-j1"};
        args.insert(args.end(), files.begin(), files.end());
        const Run c = spawn(args, {"LC_ALL=C"});
        const Run de = spawn(args, {"LC_ALL=de_DE.UTF-8", "LOCPATH=" + locpath.string()});
        std::printf("locale %-5s: C exit %d, %zu bytes; de_DE.UTF-8 exit %d, %zu bytes: %s\n", format.c_str(),
                    c.status, c.out.size(), de.status, de.out.size(),
                    c.out == de.out ? "identical" : "DIFFERENT");
        if (c.status != de.status || c.out != de.out) fail("output differs between LC_ALL=C and de_DE.UTF-8");
        if (c.out.empty()) fail("no output");
    }
    return g_failures == 0 ? 0 : 1;
}

int group_hygiene() {
    std::vector<Case> cases;
    // U+009B (CSI) inside an attribute value that libxml2 quotes in its message.
    const std::string csi = "\xC2\x9B";
    Case c1{"c1_in_attribute",
            kDecl + "<Animdef Name=\"" + csi + "[31m\">\n<Sensor Active=\"" + csi + "2\"/>\n</Animdef>\n",
            {},
            1,
            {"[SCHEMA_INVALID]", "\\u009b"}};
    cases.push_back(c1);
    // Control bytes in a well-formedness error's source line (XML forbids them; libxml2 quotes them).
    Case c0{"c0_in_malformed", kDecl + "<Animdef Name=\"\x1b[2J\x07\x7f\"/>\n", {}, 1, {"[XML_MALFORMED]"}};
    cases.push_back(c0);
    int rc = run_group("hygiene", cases);

    // An input path with ESC (and a C1 control) in it.
    const fs::path dir = g_work / "hygiene";
    // (JSON and SARIF with a C1 control: see regressions.)
    const fs::path esc = dir / ("esc_\x1b[31mred\x1b[0m_\xC2\x9B.xml");
    write_file(esc, kDecl + "<Animdef>\n<Sensor Active=\"2\"/>\n</Animdef>\n");
    const fs::path esc_only = dir / ("esc_\x1b[31mred\x1b[0m.xml");
    write_file(esc_only, kDecl + "<Animdef>\n<Sensor Active=\"2\"/>\n</Animdef>\n");
    for (const auto& [format, path] : std::vector<std::pair<std::string, fs::path>>{
             {"text", esc}, {"json", esc_only}, {"sarif", esc_only}}) {
        const Run r = spawn({g_hsfanim, "lint", "--color=never", "--format=" + format, path.string()});
        std::printf("%-36s %4d %8.1f %9ld\n", ("hygiene.esc_in_path_" + format).c_str(), r.status, r.ms,
                    r.rss_kib);
        if (r.status != 1) fail("esc_in_path: exit " + std::to_string(r.status) + "\n" + r.out);
        if (control_byte(r.out)) fail("esc_in_path (" + format + "): raw control byte in:\n" + r.out);
        if (r.out.find("SCHEMA_INVALID") == std::string::npos)
            fail("esc_in_path: no SCHEMA_INVALID\n" + r.out);
    }
    // The same through a directory argument, and an unreadable one (IO_CANNOT_READ names the path).
    const Run missing = spawn({g_hsfanim, "lint", "--color=never", (dir / "no\x1b[1mfile.xml").string()});
    std::printf("%-36s %4d %8.1f %9ld\n", "hygiene.esc_in_missing_path", missing.status, missing.ms,
                missing.rss_kib);
    if (missing.status != 3 || control_byte(missing.out)) fail("esc_in_missing_path:\n" + missing.out);
    return rc == 0 && g_failures == 0 ? 0 : 1;
}

int group_exit_codes() {
    const fs::path dir = g_work / "exit_codes";
    const std::string ok_xml = kDecl + "<Animdef Name=\"a\"/>\n";
    write_file(dir / "ok.xml", ok_xml);
    write_file(dir / "bad.xml", kDecl + "<Animdef>\n<Sensor Active=\"2\"/>\n</Animdef>\n");
    write_file(dir / "deep.xml", kDecl + "<Animdef>" + repeat("<Animation>", 100) + "\n");
    write_file(dir / "broken.xsd",
               "<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\"><xs:element name=\"a\" "
               "type=\"nope:Type\"/></xs:schema>\n");
    fs::create_directories(dir / "a_dir");
    Listener listener;
    const std::string url = "http://127.0.0.1:" + std::to_string(listener.port());
    write_file(dir / "xsi.xml",
               kDecl + "<Animdef " + kXsi + " xsi:noNamespaceSchemaLocation=\"" + url + "/s.xsd\"/>\n");
    struct E {
        std::string name;
        std::vector<std::string> args;
        int exit;
        std::string expect;
    };
    const std::string d = dir.string() + "/";
    const std::vector<E> cases = {
        {"ok", {d + "ok.xml"}, 0, ""},
        {"input_error", {d + "bad.xml"}, 1, "[SCHEMA_INVALID]"},
        {"usage_error", {"--frobnicate", d + "ok.xml"}, 2, "unknown option"},
        {"usage_no_input", {}, 2, "no input files"},
        {"missing_input", {d + "missing.xml"}, 3, "[IO_CANNOT_READ]"},
        {"missing_among_valid", {d + "ok.xml", d + "missing.xml"}, 3, "[IO_CANNOT_READ]"},
        {"missing_beats_errors", {d + "bad.xml", d + "missing.xml"}, 3, "[IO_CANNOT_READ]"},
        {"limit_size", {"--max-file-size", "10", d + "ok.xml"}, 1, "[LIMIT_FILE_SIZE]"},
        {"limit_depth", {d + "deep.xml"}, 1, "[LIMIT_DEPTH]"},
        // A schema that does not compile is an internal error, never "valid", and the
        // instance's own schema hint is not followed (reliability.md §1.2, §7 A.8).
        {"internal_broken_schema", {"--schema", d + "broken.xsd", d + "xsi.xml"}, 4, "[INTERNAL_ERROR]"},
        {"stdin_is_empty", {"-"}, 1, "<stdin>"},
    };
    std::printf("%-36s %4s %8s %9s\n", "case", "exit", "ms", "RSS KiB");
    for (const E& e : cases) {
        std::vector<std::string> args = {g_hsfanim, "lint", "--color=never"};
        args.insert(args.end(), e.args.begin(), e.args.end());
        const Run r = spawn(args);
        std::printf("%-36s %4d %8.1f %9ld\n", ("exit_codes." + e.name).c_str(), r.status, r.ms, r.rss_kib);
        if (r.status != e.exit)
            fail(e.name + ": exit " + std::to_string(r.status) + ", expected " + std::to_string(e.exit) +
                 "\n" + r.out);
        if (!e.expect.empty() && r.out.find(e.expect) == std::string::npos)
            fail(e.name + ": no " + e.expect + "\n" + r.out);
    }
    if (listener.connections() != 0)
        fail("the broken-schema run connected to the xsi:noNamespaceSchemaLocation");
    return g_failures == 0 ? 0 : 1;
}

// Every input of the xxe and entities groups under strace: openat only of the input and of
// system files, no connect at all.
int group_strace() {
    if (g_strace.empty() || access(g_strace.c_str(), X_OK) != 0) {
        std::printf("SKIP: strace not found\n");
        return kSkip;
    }
    g_work /= "strace";  // its own copies: the other groups may run at the same time
    group_xxe();         // writes the inputs (and checks them once more)
    group_entities();
    g_failures = 0;
    const std::vector<std::string> allowed = {
        // The dynamic loader and libraries, the CPU count, the sanitizers' /proc reads, locales.
        "/etc/ld.so.cache", "/lib/",      "/lib64/",   "/usr/lib/",        "/sys/devices/system/cpu/",
        "/proc/self/",      "/proc/sys/", "/dev/null", "/usr/lib/locale/", "/usr/share/locale/"};
    int inputs = 0;
    for (const std::string_view group_name : {"xxe", "entities"}) {
        const std::string group(group_name);
        for (const auto& e : fs::directory_iterator(g_work / group)) {
            if (e.path().extension() != ".xml") continue;
            ++inputs;
            const fs::path log = e.path().string() + ".strace";
            const Run r = spawn({g_strace, "-f", "-qq", "-e", "trace=openat,open,connect,socket", "-o",
                                 log.string(), g_hsfanim, "lint", e.path().string()},
                                {"ASAN_OPTIONS=detect_leaks=0"});  // LSan cannot run under ptrace
            if (r.status >= 2) fail(e.path().string() + ": exit " + std::to_string(r.status) + "\n" + r.out);
            std::istringstream lines(read_text(log));
            bool saw_input = false;
            for (std::string line; std::getline(lines, line);) {
                if (line.find("connect(") != std::string::npos || line.find("socket(") != std::string::npos) {
                    fail(e.path().filename().string() + ": " + line);
                    continue;
                }
                const std::size_t q = line.find('"');
                if (q == std::string::npos) continue;
                const std::size_t q2 = line.find('"', q + 1);
                const std::string path = line.substr(q + 1, q2 - q - 1);
                if (path == e.path().string()) {
                    saw_input = true;
                    continue;
                }
                const bool system = std::any_of(allowed.begin(), allowed.end(),
                                                [&](const std::string& p) { return path.starts_with(p); });
                if (!system) fail(e.path().filename().string() + " opened " + path + ": " + line);
            }
            // Proves the trace worked: the input itself must have been seen being opened.
            if (!saw_input) fail(e.path().filename().string() + ": the trace shows no openat of the input");
        }
    }
    std::printf("strace: %d inputs, %d unexpected openat/connect\n", inputs, g_failures);
    return g_failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(
            stderr,
            "usage: hostile_lint HSFANIM WORKDIR GROUP [--strace PATH] [--sanitized] [--unoptimized]\n");
        return 2;
    }
    // Big inputs are built in memory and must go back to the system once written (see
    // run_group): a fixed mmap threshold keeps glibc from moving them onto the heap.
    mallopt(M_MMAP_THRESHOLD, 128 * 1024);
    g_hsfanim = argv[1];
    g_work = argv[2];
    const std::string group = argv[3];
    for (int i = 4; i < argc; ++i) {
        const std::string_view a = argv[i];
        if (a == "--strace" && i + 1 < argc) g_strace = argv[++i];
        // Sanitizers (with coverage instrumentation) cost up to ~10x time and shadow memory; -O0 ~3x.
        if (a == "--sanitized") {
            g_time_scale *= 10;
            g_rss_scale = 8;
            g_runs = 1;
        }
        if (a == "--unoptimized") g_time_scale *= 3;
    }
    fs::create_directories(g_work);
    const std::map<std::string, std::function<int()>> groups = {
        {"xxe", group_xxe},
        {"entities", group_entities},
        {"gzip", group_gzip},
        {"depth", group_depth},
        {"size_cap", group_size_cap},
        {"many_errors", group_many_errors},
        {"big_lines", group_big_lines},
        {"numbers", group_numbers},
        {"regressions", group_regressions},
        {"locale", group_locale},
        {"hygiene", group_hygiene},
        {"exit_codes", group_exit_codes},
        {"strace", group_strace},
    };
    const auto it = groups.find(group);
    if (it == groups.end()) {
        std::fprintf(stderr, "unknown group '%s'\n", group.c_str());
        return 2;
    }
    const int rc = it->second();
    if (rc == kSkip) return kSkip;
    return rc == 0 && g_failures == 0 ? 0 : 1;
}
