// The streaming reader: libxml2 SAX2 events, with the XSD validator plugged
// into the same stream (xmlSchemaSAXPlug), build the document model in one
// pass over the bytes, without a DOM.
//
// Locations: libxml2 gives line:col for well-formedness errors but nothing
// useful for elements and attributes in SAX mode, so we derive them from
// the raw bytes. When the start-element callback runs, the parser sits on
// the '>' (or the '/' of "/>") of the start tag; the tag's '<' is the
// nearest '<' before it, because '<' cannot occur inside attribute values.
// Attribute positions come from re-scanning that (well-formed) tag. When the
// end-element callback runs, the parser sits just past the end tag, so a
// list element's content is [end of start tag, '<' of the end tag).
#include "xml_reader.h"

#include <libxml/parser.h>
#include <libxml/parserInternals.h>
#include <libxml/xmlerror.h>
#include <libxml/xmlschemas.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "hsfanim/model/item_parser.h"

namespace hsfanim::model {
namespace {

using diag::Code;
using diag::Location;

enum class Elem : std::uint8_t {
    unknown, foreign, animdef, target_object, sub_target, animation, timeline, interpolator,
    sensor, condition, action,
};

struct ElemName {
    std::string_view name;
    Elem elem;
    InterpKind kind = InterpKind::pos;
};

constexpr std::array kElements = {
    ElemName{"Animdef", Elem::animdef},
    ElemName{"BehaviorManager", Elem::animdef},
    ElemName{"TargetObject", Elem::target_object},
    ElemName{"SubTarget", Elem::sub_target},
    ElemName{"Animation", Elem::animation},
    ElemName{"Timeline", Elem::timeline},
    ElemName{"PosInterpolator", Elem::interpolator, InterpKind::pos},
    ElemName{"QuatRotInterpolator", Elem::interpolator, InterpKind::quat_rot},
    ElemName{"AxisRotInterpolator", Elem::interpolator, InterpKind::axis_rot},
    ElemName{"ScaleInterpolator", Elem::interpolator, InterpKind::scale},
    ElemName{"ColorInterpolator", Elem::interpolator, InterpKind::color},
    ElemName{"SegSwitchInterpolator", Elem::interpolator, InterpKind::seg_switch},
    ElemName{"AttSwitchInterpolator", Elem::interpolator, InterpKind::att_switch},
    ElemName{"VertexMorphInterpolator", Elem::interpolator, InterpKind::vertex_morph},
    ElemName{"ColorMorphInterpolator", Elem::interpolator, InterpKind::color_morph},
    ElemName{"TrailInterpolator", Elem::interpolator, InterpKind::trail},
    ElemName{"MatrixInterpolator", Elem::interpolator, InterpKind::matrix},
    ElemName{"SegMoveInterpolator", Elem::interpolator, InterpKind::seg_move},
    ElemName{"InstanceCreateInterpolator", Elem::interpolator, InterpKind::instance_create},
    ElemName{"Sensor", Elem::sensor},
    ElemName{"Condition", Elem::condition},
    ElemName{"Action", Elem::action},
};

// HoteamSoft SView's dialect (hoops-mvo-reference.md §11): recognised, skipped.
constexpr std::array<std::string_view, 12> kForeign = {
    "SimulationAnimation", "VisibleInterpolator", "PivotInterpolator", "SoundInterpolator",
    "NormalInterpolator",  "InitTargetObject",    "AnimationStep",     "AnimationStepManager",
    "ProcessManager",      "Process",             "ProcessTargetObject", "CSBehaviorAction",
};

const ElemName* classify(std::string_view name) {
    for (const ElemName& e : kElements) {
        if (e.name == name) return &e;
    }
    return nullptr;
}

bool is_foreign(std::string_view name) {
    return std::find(kForeign.begin(), kForeign.end(), name) != kForeign.end();
}

// Where each known element may appear (DECISIONS.md §2, reference §2).
bool allowed_in(Elem child, Elem parent) {
    switch (child) {
        case Elem::target_object:
        case Elem::sensor: return parent == Elem::animdef;
        case Elem::sub_target: return parent == Elem::target_object;
        case Elem::animation:
            return parent == Elem::animdef || parent == Elem::target_object || parent == Elem::animation;
        case Elem::timeline:
        case Elem::interpolator: return parent == Elem::animation;
        case Elem::condition:
        case Elem::action: return parent == Elem::sensor;
        default: return false;
    }
}

std::string_view trim(std::string_view s) {
    const auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (!s.empty() && ws(s.front())) s.remove_prefix(1);
    while (!s.empty() && ws(s.back())) s.remove_suffix(1);
    return s;
}

// An attribute as SAX gives it (decoded value) plus where it is in the source.
struct RawAttr {
    std::string qname;
    std::string value;
    Offset name_at = 0;
    Offset value_at = 0;
    Offset value_end = 0;
    bool prefixed = false;
    // Set by assign(): the text has the lexical form the XSD accepts (so no
    // schema error will come) but the value is beyond what the model holds.
    mutable bool out_of_range = false;
};

// Decodes an attribute value as XML defines it: character and predefined
// entity references replaced, TAB/CR/LF normalised to spaces. libxml2's
// SAX2 callback hands values with '&' re-escaped as "&#38;" when entities
// are not substituted, so the raw bytes are the reliable source.
std::string decode_attribute(std::string_view raw) {
    // Nearly every value has nothing to decode: one copy (callgrind on markup
    // put the byte-by-byte loop at 6% of lint's instructions).
    const auto plain = [](char c) { return c != '&' && c != '\t' && c != '\n' && c != '\r'; };
    std::size_t first = 0;
    while (first < raw.size() && plain(raw[first])) ++first;
    if (first == raw.size()) return std::string(raw);
    std::string out;
    out.reserve(raw.size());
    out.append(raw.substr(0, first));
    for (std::size_t i = first; i < raw.size(); ++i) {
        const char c = raw[i];
        if (c == '\t' || c == '\n' || c == '\r') {
            out += ' ';
            continue;
        }
        if (c != '&') {
            out += c;
            continue;
        }
        const std::size_t semi = raw.find(';', i);
        if (semi == std::string_view::npos) {
            out += c;
            continue;
        }
        const std::string_view ref = raw.substr(i + 1, semi - i - 1);
        if (ref == "amp") out += '&';
        else if (ref == "lt") out += '<';
        else if (ref == "gt") out += '>';
        else if (ref == "quot") out += '"';
        else if (ref == "apos") out += '\'';
        else if (!ref.empty() && ref[0] == '#') {
            const bool hex = ref.size() > 1 && ref[1] == 'x';
            unsigned long cp = 0;
            for (char d : ref.substr(hex ? 2 : 1)) {
                const int v = (d >= '0' && d <= '9') ? d - '0'
                              : hex && (d | 0x20) >= 'a' && (d | 0x20) <= 'f' ? (d | 0x20) - 'a' + 10
                                                                               : -1;
                if (v < 0 || cp > 0x10FFFF) break;
                cp = cp * (hex ? 16U : 10U) + static_cast<unsigned long>(v);
            }
            // UTF-8 encoding of the code point (libxml2 has checked it is legal).
            if (cp < 0x80) {
                out += static_cast<char>(cp);
            } else if (cp < 0x800) {
                out += static_cast<char>(0xC0 | (cp >> 6));
                out += static_cast<char>(0x80 | (cp & 0x3F));
            } else if (cp < 0x10000) {
                out += static_cast<char>(0xE0 | (cp >> 12));
                out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
                out += static_cast<char>(0x80 | (cp & 0x3F));
            } else {
                out += static_cast<char>(0xF0 | (cp >> 18));
                out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
                out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
                out += static_cast<char>(0x80 | (cp & 0x3F));
            }
        } else {
            out.append(raw.substr(i, semi - i + 1));  // cannot happen: DOCTYPE is refused
        }
        i = semi;
    }
    return out;
}

// Only digits, signs, points, exponents, brackets and blanks: the XSD's
// lexical space for our numeric attributes.
bool numeric_chars(std::string_view s) {
    return !s.empty() && s.find_first_not_of("0123456789+-.eE[] \t\r\n") == std::string_view::npos;
}

std::size_t count_tokens(std::string_view s) {
    std::size_t n = 0;
    bool in = false;
    for (char c : s) {
        const bool sep = c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '[' || c == ']';
        if (!sep && !in) ++n;
        in = !sep;
    }
    return n;
}

template <class T>
void fill(Attr<T>& a, const RawAttr& r) {
    a.present = true;
    a.text = r.value;
    a.name_at = r.name_at;
    a.value_at = r.value_at;
}

void assign(Attr<std::string>& a, const RawAttr& r) { fill(a, r); }

void assign(Attr<std::int64_t>& a, const RawAttr& r) {
    fill(a, r);
    a.value = parse_integer(trim(r.value));
    r.out_of_range = !a.value && numeric_chars(trim(r.value)) && count_tokens(r.value) == 1;
}

template <std::size_t N>
void assign(Attr<std::array<double, N>>& a, const RawAttr& r) {
    fill(a, r);
    std::vector<double> v;
    if (parse_number_list(trim(r.value), v) && v.size() == N) {
        std::array<double, N> out{};
        std::copy(v.begin(), v.end(), out.begin());
        a.value = out;
    } else {
        r.out_of_range = numeric_chars(trim(r.value)) && count_tokens(r.value) == N;
    }
}

void assign(Attr<std::vector<std::int64_t>>& a, const RawAttr& r) {
    fill(a, r);
    std::vector<std::int64_t> out;
    std::string_view rest = r.value;
    while (true) {
        rest = trim(rest);
        if (rest.empty()) break;
        const std::size_t n = rest.find_first_of(" \t\r\n");
        const auto v = parse_integer(rest.substr(0, n));
        if (!v) return;
        out.push_back(*v);
        if (n == std::string_view::npos) break;
        rest.remove_prefix(n);
    }
    a.value = std::move(out);
}

// Leaves `v`'s items in a vector of their exact size and gives its storage,
// emptied, to `storage`.
template <class T>
void keep_exact(std::vector<T>& v, std::vector<T>& storage) {
    std::vector<T> exact(std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
    v.swap(exact);
    storage = std::move(exact);
    storage.clear();
}

// Attribute binding per element: true when the attribute is known.
bool bind(Animdef& x, std::string_view n, const RawAttr& r) {
    if (n == "Name") return assign(x.name, r), true;
    if (n == "Version") return assign(x.version, r), true;
    if (n == "Vendor") return assign(x.vendor, r), true;
    if (n == "TicksPerSecond") return assign(x.ticks_per_second, r), true;
    if (n == "Delay") return assign(x.delay, r), true;
    if (n == "File") return assign(x.file, r), true;
    return false;
}

bool bind(TargetObject& x, std::string_view n, const RawAttr& r) {
    if (n == "Name") return assign(x.name, r), true;
    if (n == "Path") return assign(x.path_attr, r), true;
    if (n == "Pivot") return assign(x.pivot, r), true;
    if (n == "Collision") return assign(x.collision, r), true;
    if (n == "Rotation") return assign(x.rotation, r), true;
    if (n == "Scale") return assign(x.scale, r), true;
    return false;
}

bool bind(SubTarget& x, std::string_view n, const RawAttr& r) {
    if (n == "Name") return assign(x.name, r), true;
    if (n == "Type") return assign(x.type, r), true;
    if (n == "Indices") return assign(x.indices, r), true;
    return false;
}

bool bind(Animation& x, std::string_view n, const RawAttr& r) {
    if (n == "Name") return assign(x.name, r), true;
    if (n == "Target") return assign(x.target, r), true;
    if (n == "Loop") return assign(x.loop, r), true;
    if (n == "RLoop") return assign(x.rloop, r), true;
    if (n == "Delay") return assign(x.delay, r), true;
    if (n == "Active") return assign(x.active, r), true;
    if (n == "InstanceOf") return assign(x.instance_of, r), true;
    if (n == "CurrentTick") return assign(x.current_tick, r), true;
    if (n == "AccelTime") return assign(x.accel_time, r), true;
    if (n == "DecelTime") return assign(x.decel_time, r), true;
    return false;
}

bool bind(Timeline& x, std::string_view n, const RawAttr& r) {
    if (n == "Modifiers") return assign(x.modifiers_attr, r), true;
    return false;
}

bool bind(Interpolator& x, std::string_view n, const RawAttr& r) {
    if (n == "Name") return assign(x.name, r), true;
    if (n == "Modifiers") return assign(x.modifiers_attr, r), true;
    switch (x.kind) {
        case InterpKind::pos:
            if (n == "FollowPath") return assign(x.follow_path, r), true;
            if (n == "Direction") return assign(x.direction, r), true;
            break;
        case InterpKind::color:
            if (n == "Type") return assign(x.type, r), true;
            if (n == "GeomType") return assign(x.geom_type, r), true;
            break;
        case InterpKind::trail:
            if (n == "Type") return assign(x.type, r), true;
            if (n == "Color") return assign(x.color, r), true;
            if (n == "Weight") return assign(x.weight, r), true;
            if (n == "Style") return assign(x.style, r), true;
            break;
        case InterpKind::color_morph:
            if (n == "UseFIndex") return assign(x.use_findex, r), true;
            break;
        default: break;
    }
    return false;
}

bool bind(Sensor& x, std::string_view n, const RawAttr& r) {
    if (n == "Name") return assign(x.name, r), true;
    if (n == "Active") return assign(x.active, r), true;
    if (n == "Delay") return assign(x.delay, r), true;
    return false;
}

bool bind(Condition& x, std::string_view n, const RawAttr& r) {
    if (n == "Target") return assign(x.target, r), true;
    if (n == "Event") return assign(x.event, r), true;
    if (n == "Value") return assign(x.value, r), true;
    if (n == "Invert") return assign(x.invert, r), true;
    if (n == "IdleOnly") return assign(x.idle_only, r), true;
    return false;
}

bool bind(Action& x, std::string_view n, const RawAttr& r) {
    if (n == "Target") return assign(x.target, r), true;
    if (n == "Type") return assign(x.type, r), true;
    if (n == "Value") return assign(x.value, r), true;
    if (n == "Delay") return assign(x.delay, r), true;
    return false;
}

struct Frame {
    Elem elem = Elem::unknown;
    void* node = nullptr;  // the model object, typed by `elem`
    std::string name;
    std::string path;
    Offset at = 0;          // the start tag's '<'
    Offset content_at = 0;  // just past the start tag
    bool empty_tag = false; // written <X/>
    bool skip = false;      // inside a subtree the model does not hold
    std::vector<std::pair<std::string, std::uint32_t>> child_counts;

    std::string child_path(const std::string& child) {
        std::uint32_t nth = 1;
        const auto seen = std::find_if(child_counts.begin(), child_counts.end(),
                                       [&](const auto& count) { return count.first == child; });
        if (seen != child_counts.end()) {
            nth = ++seen->second;
        } else {
            child_counts.emplace_back(child, 1);
        }
        // Built in place: one allocation per element, not one per piece.
        const std::string index = std::to_string(nth);
        std::string out;
        out.reserve(path.size() + child.size() + index.size() + 3);
        out.append(path).append("/").append(child).append("[").append(index).append("]");
        return out;
    }
};

class Reader {
public:
    Reader(const diag::SourcePtr& source, const LoadOptions& options, diag::DiagnosticSink& sink)
        : source_(source), text_(source->text()), options_(options), sink_(sink), items_(source, sink) {
        doc_.source = source;
    }

    std::optional<Document> run(xmlSchemaPtr schema);

private:
    // No exception may unwind through libxml2 (C, and its parser would be
    // left half-way, never freed, with its error handler still pointing
    // here): the callbacks keep the first one (std::bad_alloc, mostly), stop
    // the parse, and run() rethrows it once libxml2's state is freed.
    template <class Fn>
    static void guarded(void* ud, Fn&& fn) {
        auto* r = static_cast<Reader*>(ud);
        if (r->failure_) return;
        try {
            fn(*r);
        } catch (...) {
            r->failure_ = std::current_exception();
            r->stop();
        }
    }
    static void on_start(void* ud, const xmlChar* local, const xmlChar* prefix, const xmlChar* uri,
                         int, const xmlChar**, int nb_attributes, int,
                         const xmlChar** attributes) {
        guarded(ud, [&](Reader& r) { r.start(local, prefix, uri, nb_attributes, attributes); });
    }
    static void on_end(void* ud, const xmlChar*, const xmlChar*, const xmlChar*) {
        guarded(ud, [](Reader& r) { r.end(); });
    }
    static void on_doctype(void* ud, const xmlChar*, const xmlChar*, const xmlChar*) {
        guarded(ud, [](Reader& r) { r.doctype(); });
    }
    static void on_error(void* ud, xmlErrorPtr e) {
        guarded(ud, [e](Reader& r) { r.error(e); });
    }
    static void on_generic_error(void*, const char*, ...) {}

    Offset consumed() const {
        const long n = xmlByteConsumed(ctxt_);
        if (n < 0) return 0;
        return static_cast<Offset>(std::min<long>(n, static_cast<long>(text_.size())));
    }
    Location loc(Offset at) const { return Location::at(source_, at); }

    void start(const xmlChar* local, const xmlChar* prefix, const xmlChar* uri, int nb_attributes,
               const xmlChar** attributes);
    void end();
    void doctype();
    void error(xmlErrorPtr e);
    void stop() {
        stopped_ = true;
        // Not xmlStopParser: in libxml2 2.9.14 it frees the parser's input at
        // once (xmlHaltParser), and when called from an element callback the
        // XSD plug's handler, which runs after ours (startElementNsSplit),
        // reads the freed buffer (heap-use-after-free; fuzz_lint found it
        // against an instrumented libxml2, corpus/regress/fuzz_lint/). This
        // ends the parse as xmlHaltParser does, and leaves the input to
        // xmlFreeParserCtxt.
        if (ctxt_ != nullptr) {
            ctxt_->instate = XML_PARSER_EOF;
            ctxt_->disableSAX = 1;
            ctxt_->errNo = XML_ERR_USER_STOP;
        }
    }

    void scan_tag(Offset lt, Offset gt, int nb_attributes, const xmlChar** attributes);
    template <class T>
    void bind_all(T& node, const std::string& elem_name, const std::string& path);
    void* create(Frame& parent, Elem elem, InterpKind kind, Offset at, std::string path);
    void stray(Stray::What what, Offset at, std::string name, const Frame* parent);

    const diag::SourcePtr& source_;
    std::string_view text_;
    const LoadOptions& options_;
    diag::DiagnosticSink& sink_;
    ItemParser items_;
    Interpolator key_storage_;  // with a KeyConsumer: where the keys it takes are parsed (end())
    xmlParserCtxtPtr ctxt_ = nullptr;
    Document doc_;
    std::vector<Frame> stack_;
    unsigned depth_ = 0;
    bool saw_root_ = false;
    bool stopped_ = false;
    bool malformed_reported_ = false;
    std::exception_ptr failure_;  // thrown inside a callback; rethrown by run()

    // For locating schema errors, which libxml2 raises right after our
    // start/end callbacks for the element they are about.
    std::vector<RawAttr> attrs_;   // of the last started element
    // Where the last start tag's attributes are (scan_tag's; kept to reuse its storage).
    struct AttrPos {
        std::string_view qname;
        Offset name_at, value_at, value_end;
    };
    std::vector<AttrPos> attr_pos_;
    std::string last_name_;        // last started or ended element
    Offset last_at_ = 0;           // its '<'
};

void Reader::scan_tag(Offset lt, Offset gt, int nb_attributes, const xmlChar** attributes) {
    attrs_.clear();
    // Positions first: re-scan the start tag, which libxml2 found well-formed.
    std::vector<AttrPos>& pos = attr_pos_;
    pos.clear();
    Offset i = lt + 1;
    const auto is_ws = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (i < gt && !is_ws(text_[i]) && text_[i] != '/' && text_[i] != '>') ++i;  // the name
    while (i < gt) {
        while (i < gt && is_ws(text_[i])) ++i;
        if (i >= gt || text_[i] == '/' || text_[i] == '>') break;
        const Offset name_at = i;
        while (i < gt && !is_ws(text_[i]) && text_[i] != '=') ++i;
        const std::string_view qname = text_.substr(name_at, i - name_at);
        while (i < gt && text_[i] != '"' && text_[i] != '\'') ++i;
        if (i >= gt) break;
        const char q = text_[i];
        const Offset value_at = ++i;
        while (i < gt && text_[i] != q) ++i;
        pos.push_back({qname, name_at, value_at, i});
        ++i;
    }
    for (int k = 0; k < nb_attributes; ++k) {
        const xmlChar* const* a = attributes + 5 * k;
        RawAttr r;
        const char* local = reinterpret_cast<const char*>(a[0]);
        const char* pfx = reinterpret_cast<const char*>(a[1]);
        r.prefixed = pfx != nullptr;
        r.qname = pfx != nullptr ? std::string(pfx) + ":" + local : std::string(local);
        bool found = false;
        for (const AttrPos& p : pos) {
            if (p.qname == r.qname) {
                r.name_at = p.name_at;
                r.value_at = p.value_at;
                r.value_end = p.value_end;
                r.value = decode_attribute(text_.substr(p.value_at, p.value_end - p.value_at));
                found = true;
                break;
            }
        }
        if (!found) r.value.assign(reinterpret_cast<const char*>(a[3]), static_cast<std::size_t>(a[4] - a[3]));
        attrs_.push_back(std::move(r));
    }
}

template <class T>
void Reader::bind_all(T& node, const std::string& elem_name, const std::string& path) {
    for (const RawAttr& r : attrs_) {
        if (r.prefixed) continue;  // xsi:..., xml:...: not ours to judge
        if (!bind(node, r.qname, r)) {
            doc_.strays.push_back({Stray::What::unknown_attribute, r.name_at, r.qname, elem_name,
                                   path + "/@" + r.qname});
        } else if (r.out_of_range) {
            sink_.report(Code::NUMBER_INVALID, loc(r.value_at), {r.value, " (out of range)"},
                         path + "/@" + r.qname);
        }
    }
    if constexpr (std::is_same_v<T, Timeline> || std::is_same_v<T, Interpolator>) {
        if (node.modifiers_attr.present) {
            const RawAttr* r = nullptr;
            for (const RawAttr& a : attrs_) {
                if (a.qname == "Modifiers") r = &a;
            }
            items_.modifiers(r->value_at, r->value_end, path + "/@Modifiers", node.modifiers);
        }
    }
}

void* Reader::create(Frame& parent, Elem elem, InterpKind kind, Offset at, std::string path) {
    const std::string& name = last_name_;
    const auto init = [&](auto& vec) -> auto& {
        auto& n = vec.emplace_back();
        n.at = at;
        n.path = std::move(path);
        return n;
    };
    switch (elem) {
        case Elem::target_object: {
            auto& n = init(static_cast<Animdef*>(parent.node)->target_objects);
            bind_all(n, name, n.path);
            return &n;
        }
        case Elem::sensor: {
            auto& n = init(static_cast<Animdef*>(parent.node)->sensors);
            bind_all(n, name, n.path);
            return &n;
        }
        case Elem::sub_target: {
            auto& n = init(static_cast<TargetObject*>(parent.node)->sub_targets);
            bind_all(n, name, n.path);
            return &n;
        }
        case Elem::animation: {
            std::vector<Animation>* vec = nullptr;
            if (parent.elem == Elem::animdef) vec = &static_cast<Animdef*>(parent.node)->animations;
            if (parent.elem == Elem::target_object)
                vec = &static_cast<TargetObject*>(parent.node)->animations;
            if (parent.elem == Elem::animation) vec = &static_cast<Animation*>(parent.node)->children;
            auto& n = init(*vec);
            bind_all(n, name, n.path);
            return &n;
        }
        case Elem::timeline: {
            auto& n = init(static_cast<Animation*>(parent.node)->timelines);
            bind_all(n, name, n.path);
            return &n;
        }
        case Elem::interpolator: {
            auto& vec = static_cast<Animation*>(parent.node)->interpolators;
            auto& n = vec.emplace_back();
            n.at = at;
            n.path = std::move(path);
            n.kind = kind;
            bind_all(n, name, n.path);
            return &n;
        }
        case Elem::condition: {
            auto& n = init(static_cast<Sensor*>(parent.node)->conditions);
            bind_all(n, name, n.path);
            return &n;
        }
        case Elem::action: {
            auto& n = init(static_cast<Sensor*>(parent.node)->actions);
            bind_all(n, name, n.path);
            return &n;
        }
        default: return nullptr;
    }
}

void Reader::stray(Stray::What what, Offset at, std::string name, const Frame* parent) {
    Stray s{what, at, std::move(name), parent != nullptr ? parent->name : std::string(), {}};
    s.path = parent != nullptr ? parent->path + "/" + s.name : "/" + s.name;
    doc_.strays.push_back(std::move(s));
}

void Reader::start(const xmlChar* local_x, const xmlChar* prefix_x, const xmlChar* uri, int nb_attributes,
                   const xmlChar** attributes) {
    ++depth_;
    const Offset gt = consumed();
    Offset lt = gt;
    while (lt > 0 && text_[lt] != '<') --lt;
    if (depth_ > options_.max_depth) {
        sink_.report(Code::LIMIT_DEPTH, loc(lt), {std::to_string(depth_), std::to_string(options_.max_depth)});
        stop();
        return;
    }
    const bool empty_tag = gt < text_.size() && text_[gt] == '/';

    std::string name = reinterpret_cast<const char*>(local_x);
    if (prefix_x != nullptr) name = std::string(reinterpret_cast<const char*>(prefix_x)) + ":" + name;
    last_name_ = name;
    last_at_ = lt;

    Frame f;
    f.name = name;
    f.at = lt;
    f.empty_tag = empty_tag;
    f.content_at = empty_tag ? gt : gt + 1;

    if (!stack_.empty() && stack_.back().skip) {
        f.skip = true;
        stack_.push_back(std::move(f));
        return;
    }
    scan_tag(lt, gt, nb_attributes, attributes);

    const ElemName* known = uri == nullptr ? classify(name) : nullptr;
    if (stack_.empty()) {
        saw_root_ = true;
        doc_.root_name = name;
        doc_.root_at = lt;
        f.path = "/" + name;
        if (known != nullptr && known->elem == Elem::animdef) {
            f.elem = Elem::animdef;
            f.node = &doc_.animdef;
            doc_.animdef.at = lt;
            doc_.animdef.path = f.path;
            doc_.animdef.is_behavior_manager = name == "BehaviorManager";
            bind_all(doc_.animdef, name, f.path);
        } else {
            f.skip = true;  // ROOT_ELEMENT is the checker's
        }
        stack_.push_back(std::move(f));
        return;
    }

    Frame& parent = stack_.back();
    f.path = parent.child_path(name);
    if (parent.elem == Elem::timeline || parent.elem == Elem::interpolator) {
        f.skip = true;  // elements inside list content: the schema reports them
    } else if (known == nullptr) {
        stray(is_foreign(name) ? Stray::What::foreign_element : Stray::What::unknown_element, lt, name,
              &parent);
        doc_.strays.back().path = f.path;
        f.skip = true;
    } else if (!allowed_in(known->elem, parent.elem)) {
        stray(Stray::What::misplaced_element, lt, name, &parent);
        doc_.strays.back().path = f.path;
        f.skip = true;
    } else {
        f.elem = known->elem;
        f.node = create(parent, known->elem, known->kind, lt, f.path);
    }
    stack_.push_back(std::move(f));
}

void Reader::end() {
    if (stack_.empty()) return;
    --depth_;
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    last_name_ = f.name;
    last_at_ = f.at;
    if (f.skip || (f.elem != Elem::timeline && f.elem != Elem::interpolator)) return;

    Offset content_end = f.content_at;
    if (!f.empty_tag) {
        Offset e = consumed();
        while (e > f.content_at && text_[e - 1] != '<') --e;
        content_end = e > f.content_at ? e - 1 : f.content_at;
    }
    const std::size_t errors_before = sink_.errors();
    // The consumer gets the parent frame's node, the Animation (allowed_in),
    // which stays where it is until it ends.
    if (f.elem == Elem::timeline) {
        auto* t = static_cast<Timeline*>(f.node);
        t->content_at = f.content_at;
        items_.timeline(f.content_at, content_end, f.path, *t);
        t->malformed = sink_.errors() > errors_before;
        if (options_.key_consumer != nullptr &&
            options_.key_consumer->take(doc_, *static_cast<const Animation*>(stack_.back().node), *t)) {
            t->drop_entries();
        }
    } else {
        auto* ip = static_cast<Interpolator*>(f.node);
        ip->content_at = f.content_at;
        if (options_.key_consumer == nullptr) {
            items_.keys(f.content_at, content_end, f.path, *ip);
            ip->malformed = sink_.errors() > errors_before;
            return;
        }
        // Keys the consumer takes are parsed into storage reused from element to element:
        // allocating each element's afresh, and touching new pages for it, was most of the
        // malloc and page-fault time left in lint (perf). What stays in the model is copied
        // out at its exact size.
        ip->keys.swap(key_storage_.keys);  // ip's are empty, key_storage_'s empty with room
        ip->numbers.swap(key_storage_.numbers);
        ip->key_extras.swap(key_storage_.key_extras);
        items_.keys(f.content_at, content_end, f.path, *ip);
        ip->malformed = sink_.errors() > errors_before;
        if (options_.key_consumer->take(doc_, *static_cast<const Animation*>(stack_.back().node), *ip)) {
            ip->drop_keys(key_storage_);
            return;
        }
        keep_exact(ip->keys, key_storage_.keys);
        keep_exact(ip->numbers, key_storage_.numbers);
        keep_exact(ip->key_extras, key_storage_.key_extras);
    }
}

void Reader::doctype() {
    // The callback runs just after the declaration's name: the nearest
    // "<!DOCTYPE" before the parser's position is the declaration itself (an
    // earlier one may sit in a comment).
    const std::size_t at = text_.rfind("<!DOCTYPE", consumed());
    sink_.report(Code::XML_DOCTYPE, loc(at == std::string_view::npos ? consumed() : static_cast<Offset>(at)));
    stop();
}

void Reader::error(xmlErrorPtr e) {
    if (e == nullptr || e->level < XML_ERR_ERROR) return;
    if (e->code == XML_ERR_NO_MEMORY) return;  // run() reports it, from the allocation hooks' count
    std::string message = e->message != nullptr ? e->message : "error";
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();

    if (e->domain == XML_FROM_SCHEMASV) {
        // "Element 'X', attribute 'Y': ..." or "Element 'X': ...".
        Location where = loc(last_at_);
        std::string path = stack_.empty() ? std::string() : stack_.back().path;
        const std::string attr_key = "attribute '";
        if (const std::size_t a = message.find(attr_key); a != std::string::npos) {
            const std::size_t b = message.find('\'', a + attr_key.size());
            const std::string attr = message.substr(a + attr_key.size(), b - a - attr_key.size());
            for (const RawAttr& r : attrs_) {
                if (r.qname == attr) {
                    where = loc(r.value_at);
                    path += "/@" + attr;
                }
            }
        }
        sink_.report(Code::SCHEMA_INVALID, std::move(where), {std::move(message)}, std::move(path));
        return;
    }
    if (e->code == XML_ERR_USER_STOP) return;  // our own stop, already reported
    if (malformed_reported_ || stopped_) return;  // one well-formedness error: the rest cascade
    malformed_reported_ = true;
    const diag::LineCol lc{static_cast<std::uint32_t>(std::max(e->line, 1)),
                           static_cast<std::uint32_t>(std::max(e->int2, 1))};
    Location where = loc(source_->offset_of(lc));
    where.has_column = e->int2 > 0;
    sink_.report(Code::XML_MALFORMED, std::move(where), {std::move(message)});
}

std::optional<Document> Reader::run(xmlSchemaPtr schema) {
    xmlSAXHandler sax;
    std::memset(&sax, 0, sizeof sax);
    sax.initialized = XML_SAX2_MAGIC;
    sax.startElementNs = &Reader::on_start;
    sax.endElementNs = &Reader::on_end;
    sax.internalSubset = &Reader::on_doctype;
    sax.externalSubset = &Reader::on_doctype;

    xmlSAXHandlerPtr sax_ptr = &sax;
    void* user = this;
    const unsigned long allocation_failures = libxml_allocation_failures();
    // The error handlers are per thread in libxml2's threaded builds. They are
    // set first, so that even the validator's set-up reports to this reader.
    xmlSetStructuredErrorFunc(this, &Reader::on_error);
    xmlSetGenericErrorFunc(nullptr, &Reader::on_generic_error);
    // What fails outside the callbacks is reported only once libxml2's state
    // is freed: reporting allocates, and may throw.
    const char* internal = nullptr;
    bool not_well_formed = false;
    bool ok = false;
    xmlSchemaValidCtxtPtr vctxt = nullptr;
    xmlSchemaSAXPlugPtr plug = nullptr;
    if (schema != nullptr) {
        vctxt = xmlSchemaNewValidCtxt(schema);
        if (vctxt == nullptr) {
            internal = "cannot create a schema validator";
        } else {
            xmlSchemaSetValidStructuredErrors(vctxt, &Reader::on_error, this);
            plug = xmlSchemaSAXPlug(vctxt, &sax_ptr, &user);
            // Without the plug the parse would run unvalidated: never "valid".
            if (plug == nullptr) internal = "cannot plug the schema validator into the parser";
        }
    }
    if (internal == nullptr) {
        ctxt_ = xmlCreatePushParserCtxt(sax_ptr, user, nullptr, 0, nullptr);
        if (ctxt_ == nullptr) internal = "cannot create an XML parser";
    }
    if (ctxt_ != nullptr) {
        xmlCtxtUseOptions(ctxt_, XML_PARSE_NONET | XML_PARSE_BIG_LINES);
        // Feed the push parser in chunks: given everything at once it looks
        // ahead over the whole input and refuses inputs above 10 MB ("Huge
        // input lookup", XML_MAX_LOOKUP_LIMIT), which XML_PARSE_HUGE would lift
        // only together with every other limit. Offsets stay exact: they come
        // from xmlByteConsumed() and our own copy of the bytes.
        constexpr std::size_t kChunk = std::size_t{1} << 18;
        for (std::size_t off = 0; off < text_.size() && !stopped_ && ctxt_->wellFormed != 0; off += kChunk) {
            const std::size_t n = std::min(kChunk, text_.size() - off);
            xmlParseChunk(ctxt_, text_.data() + off, static_cast<int>(n), 0);
        }
        xmlParseChunk(ctxt_, nullptr, 0, 1);
        // A stopped parse still looks well-formed (errNo 111): judge by our flags.
        ok = !stopped_ && ctxt_->wellFormed != 0 && ctxt_->errNo == 0 && saw_root_;
        not_well_formed = !ok && !stopped_ && !malformed_reported_;
        xmlFreeParserCtxt(ctxt_);
        ctxt_ = nullptr;
        // -1 is an internal error in the validator: never a "valid" verdict.
        if (ok && vctxt != nullptr && xmlSchemaIsValid(vctxt) < 0) internal = "schema validation failed";
    }
    if (plug != nullptr) xmlSchemaSAXUnplug(plug);
    if (vctxt != nullptr) xmlSchemaFreeValidCtxt(vctxt);
    xmlSetStructuredErrorFunc(nullptr, nullptr);
    if (failure_) std::rethrow_exception(failure_);
    // libxml2 2.9.14 carries on after some failed allocations as if nothing
    // had happened (reliability.md §1.5): after any, nothing it said counts.
    if (libxml_allocation_failures() != allocation_failures) internal = "out of memory in libxml2";
    if (internal != nullptr) {
        sink_.report(Code::INTERNAL_ERROR, Location::file(source_), {internal});
        return std::nullopt;
    }
    if (not_well_formed) {
        sink_.report(Code::XML_MALFORMED, Location::file(source_), {"the document is not well-formed"});
    }
    if (!ok) return std::nullopt;
    return std::move(doc_);
}

}  // namespace

std::optional<Document> read_xml(const diag::SourcePtr& source, _xmlSchema* schema, const LoadOptions& options,
                                 diag::DiagnosticSink& sink) {
    Reader reader(source, options, sink);
    return reader.run(schema);
}

}  // namespace hsfanim::model
