// schema_evolution OLD.fbs NEW.fbs: the never-delete check of the evolution
// policy (schema/hsfanim.fbs, schema/history/README.md). NEW must still read
// every buffer written with OLD, field for field: it prints one line per
// violation and exits 1, else prints "OK" and exits 0; 2 is a usage error or
// a schema that does not parse.
//
// Both schemas are read by flatbuffers' own parser (flatbuffers::Parser), so
// ids, offsets, struct layouts and enum values are the ones flatc computes.
// Types are matched by fully qualified name, table fields by name and id.
//
// Why a check of our own beside `flatc --conform OLD NEW`. flatc (2.0.8, tried
// on the hand-made pairs of tests/schema/cases/) walks NEW's types, looks
// each up in OLD by name and stops at the first difference. It catches:
//   - a table field of OLD at another id ("offsets differ"), so a field
//     deleted or inserted before others is caught through its successors;
//   - a field of the same name with another type or default ("types
//     differ", "defaults differ"), a new name at an old id with another type;
//   - a struct field at another offset or of another type;
//   - an enum value with the same name and another value, an enum's
//     underlying type where a field uses the enum.
// It misses, and this check reports:
//   - a table, struct or enum of OLD that NEW no longer has (it only looks at
//     NEW's types), so also a namespace change; a table that became a struct;
//   - the deletion of a table's last field, deprecated or not (no successor
//     moves), whose id a later field could then reuse with another type;
//   - a field renamed at the same id with the same type (binary-compatible,
//     but it breaks JSON and the generated code);
//   - a field appended to a struct (the size is not compared), a struct field
//     renamed;
//   - an enum value removed or renamed (values are looked up by name);
//   - root_type and file_identifier changes;
//   - a field made required, or a new field added as required: buffers
//     written before lack it and fail verification;
//   - every violation after the first.
// And flatc 2.0.8 crashes (SIGSEGV, so the test still fails) on a field
// changed from an enum type to a plain scalar; this check names it.
//
// Allowed, as the policy says: new tables, structs and enums; fields
// appended to a table (not required); enum values appended; a field marked
// (deprecated), which keeps its id; explicit ids that keep every field's id.
#include <flatbuffers/idl.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>

namespace {

namespace fb = flatbuffers;

std::string qualified(const fb::Definition& def) {
    return def.defined_namespace != nullptr ? def.defined_namespace->GetFullyQualifiedName(def.name)
                                            : def.name;
}

// The type as written in a schema, with qualified names for named types.
std::string type_text(const fb::Type& t) {
    switch (t.base_type) {
        case fb::BASE_TYPE_VECTOR:
            return "[" + type_text(t.VectorType()) + "]";
        case fb::BASE_TYPE_ARRAY:
            return "[" + type_text(t.VectorType()) + ":" + std::to_string(t.fixed_length) + "]";
        case fb::BASE_TYPE_STRUCT:
            return t.struct_def != nullptr ? qualified(*t.struct_def) : "?struct";
        case fb::BASE_TYPE_UNION:
            return t.enum_def != nullptr ? "union " + qualified(*t.enum_def) : "?union";
        default:
            break;
    }
    // An enum's underlying type is checked with the enum.
    return t.enum_def != nullptr ? qualified(*t.enum_def) : fb::kTypeNames[t.base_type];
}

// A scalar field's default as it behaves: "null" for an optional scalar, else
// the constant, compared numerically so that `= 1` and `= 1.0` are the same.
// Other fields have none.
bool same_default(const fb::FieldDef& a, const fb::FieldDef& b) {
    if (!fb::IsScalar(a.value.type.base_type)) return true;
    if (a.IsOptional() != b.IsOptional()) return false;
    if (a.IsOptional() || a.value.constant == b.value.constant) return true;
    if (fb::IsFloat(a.value.type.base_type))
        return std::strtod(a.value.constant.c_str(), nullptr) ==
               std::strtod(b.value.constant.c_str(), nullptr);
    return a.value.constant == b.value.constant;
}

std::string default_text(const fb::FieldDef& f) {
    return f.IsOptional() ? "null" : f.value.constant;
}

// A table field's id (its vtable slot); FieldIndexToOffset's inverse.
int field_id(const fb::FieldDef& f) {
    return f.value.offset / 2 - 2;
}

bool has_attribute(const fb::Definition& def, const char* name) {
    return def.attributes.Lookup(name) != nullptr;
}

class Checker {
public:
    Checker(const fb::Parser& old_schema, const fb::Parser& new_schema, std::string new_path)
        : old_(old_schema), new_(new_schema), new_path_(std::move(new_path)) {}

    int run() {
        for (const fb::StructDef* def : old_.structs_.vec) {
            const fb::StructDef* now = new_.structs_.Lookup(qualified(*def));
            const char* kind = def->fixed ? "struct" : "table";
            if (now == nullptr) {
                report(kind, *def, "missing: a released type is never deleted or renamed");
            } else if (now->fixed != def->fixed) {
                report(kind, *def, std::string("is now a ") + (now->fixed ? "struct" : "table"));
            } else if (def->fixed) {
                check_struct(*def, *now);
            } else {
                check_table(*def, *now);
            }
        }
        for (const fb::EnumDef* def : old_.enums_.vec) check_enum(*def);
        check_root();
        if (violations_ == 0) {
            std::cout << "OK\n";
            return 0;
        }
        std::cout << violations_ << (violations_ == 1 ? " violation" : " violations")
                  << " of the evolution policy\n";
        return 1;
    }

private:
    void report(const std::string& kind, const fb::Definition& def, const std::string& what) {
        std::cout << new_path_ << ": " << kind << " " << qualified(def) << ": " << what << "\n";
        ++violations_;
    }
    void report(const std::string& kind, const fb::Definition& def, const std::string& member,
                const std::string& what) {
        report(kind, def, member + ": " + what);
    }

    void check_table(const fb::StructDef& old_def, const fb::StructDef& new_def) {
        std::map<int, const fb::FieldDef*> new_by_id;
        for (const fb::FieldDef* f : new_def.fields.vec) new_by_id[field_id(*f)] = f;
        for (const fb::FieldDef* f : old_def.fields.vec) {
            const std::string member = "field '" + f->name + "' (id " + std::to_string(field_id(*f)) + ")";
            const fb::FieldDef* now = new_def.fields.Lookup(f->name);
            if (now == nullptr) {
                const auto at = new_by_id.find(field_id(*f));
                if (at == new_by_id.end() || old_def.fields.Lookup(at->second->name) != nullptr) {
                    report("table", old_def, member,
                           "deleted: mark it (deprecated) instead, it keeps its id");
                } else {
                    report("table", old_def, member, "renamed to '" + at->second->name + "'");
                }
                continue;
            }
            if (field_id(*now) != field_id(*f)) {
                report("table", old_def, member,
                       "moved to id " + std::to_string(field_id(*now)) + ": fields are only appended");
            }
            const std::string old_type = type_text(f->value.type);
            const std::string new_type = type_text(now->value.type);
            if (old_type != new_type) {
                report("table", old_def, member, "type changed from " + old_type + " to " + new_type);
            } else if (!same_default(*f, *now)) {
                report("table", old_def, member,
                       "default changed from " + default_text(*f) + " to " + default_text(*now));
            }
            if (now->IsRequired() && !f->IsRequired()) {
                report("table", old_def, member, "made required: buffers written without it would fail");
            }
        }
        for (const fb::FieldDef* f : new_def.fields.vec) {
            if (old_def.fields.Lookup(f->name) != nullptr || !f->IsRequired()) continue;
            bool renamed = false;
            for (const fb::FieldDef* o : old_def.fields.vec)
                renamed = renamed || field_id(*o) == field_id(*f);
            if (renamed) continue;
            report("table", old_def, "new field '" + f->name + "' (id " + std::to_string(field_id(*f)) + ")",
                   "is required: buffers written before it would fail");
        }
    }

    // A released struct is frozen: same size, alignment, fields, types, order.
    void check_struct(const fb::StructDef& old_def, const fb::StructDef& new_def) {
        if (new_def.bytesize != old_def.bytesize) {
            report("struct", old_def,
                   "size changed from " + std::to_string(old_def.bytesize) + " to " +
                       std::to_string(new_def.bytesize) + " bytes");
        }
        if (new_def.minalign != old_def.minalign) {
            report("struct", old_def,
                   "alignment changed from " + std::to_string(old_def.minalign) + " to " +
                       std::to_string(new_def.minalign));
        }
        std::map<int, const fb::FieldDef*> old_by_offset;
        std::map<int, const fb::FieldDef*> new_by_offset;
        for (const fb::FieldDef* f : old_def.fields.vec) old_by_offset[f->value.offset] = f;
        for (const fb::FieldDef* f : new_def.fields.vec) new_by_offset[f->value.offset] = f;
        for (const fb::FieldDef* f : old_def.fields.vec) {
            const std::string member =
                "field '" + f->name + "' (offset " + std::to_string(f->value.offset) + ")";
            const fb::FieldDef* now = new_def.fields.Lookup(f->name);
            if (now == nullptr) {
                const auto at = new_by_offset.find(f->value.offset);
                const bool renamed =
                    at != new_by_offset.end() && old_def.fields.Lookup(at->second->name) == nullptr;
                report("struct", old_def, member,
                       renamed ? "renamed to '" + at->second->name + "'" : "deleted");
                continue;
            }
            if (now->value.offset != f->value.offset) {
                report("struct", old_def, member, "moved to offset " + std::to_string(now->value.offset));
            }
            const std::string old_type = type_text(f->value.type);
            const std::string new_type = type_text(now->value.type);
            if (old_type != new_type) {
                report("struct", old_def, member, "type changed from " + old_type + " to " + new_type);
            }
        }
        for (const fb::FieldDef* f : new_def.fields.vec) {
            if (old_def.fields.Lookup(f->name) != nullptr || old_by_offset.count(f->value.offset) != 0)
                continue;
            report("struct", old_def,
                   "field '" + f->name + "' (offset " + std::to_string(f->value.offset) + ")",
                   "added: released structs are frozen");
        }
    }

    void check_enum(const fb::EnumDef& old_def) {
        const char* kind = old_def.is_union ? "union" : "enum";
        const fb::EnumDef* now = new_.enums_.Lookup(qualified(old_def));
        if (now == nullptr) {
            report(kind, old_def, "missing: a released type is never deleted or renamed");
            return;
        }
        if (now->is_union != old_def.is_union) {
            report(kind, old_def, std::string("is now a ") + (now->is_union ? "union" : "enum"));
            return;
        }
        const std::string old_type = fb::kTypeNames[old_def.underlying_type.base_type];
        const std::string new_type = fb::kTypeNames[now->underlying_type.base_type];
        if (old_type != new_type) {
            report(kind, old_def, "underlying type changed from " + old_type + " to " + new_type);
        }
        if (has_attribute(old_def, "bit_flags") != has_attribute(*now, "bit_flags")) {
            report(kind, old_def, has_attribute(*now, "bit_flags") ? "bit_flags added" : "bit_flags removed");
        }
        for (const fb::EnumVal* v : old_def.Vals()) {
            const std::string member = "value '" + v->name + "' (" + old_def.ToString(*v) + ")";
            const fb::EnumVal* same = now->Lookup(v->name);
            if (same == nullptr) {
                const fb::EnumVal* at = nullptr;
                for (const fb::EnumVal* n : now->Vals()) {
                    if (at == nullptr && n->GetAsInt64() == v->GetAsInt64()) at = n;
                }
                report(kind, old_def, member,
                       at == nullptr ? "removed: values are never deleted" : "renamed to '" + at->name + "'");
                continue;
            }
            if (same->GetAsInt64() != v->GetAsInt64()) {
                report(kind, old_def, member, "value changed to " + now->ToString(*same));
            }
            if (old_def.is_union && type_text(same->union_type) != type_text(v->union_type)) {
                report(
                    kind, old_def, member,
                    "type changed from " + type_text(v->union_type) + " to " + type_text(same->union_type));
            }
        }
    }

    void check_root() {
        const std::string old_root =
            old_.root_struct_def_ != nullptr ? qualified(*old_.root_struct_def_) : "";
        const std::string new_root =
            new_.root_struct_def_ != nullptr ? qualified(*new_.root_struct_def_) : "";
        if (old_root != new_root) {
            std::cout << new_path_ << ": root_type changed from '" << old_root << "' to '" << new_root
                      << "'\n";
            ++violations_;
        }
        if (old_.file_identifier_ != new_.file_identifier_) {
            std::cout << new_path_ << ": file_identifier changed from \"" << old_.file_identifier_
                      << "\" to \"" << new_.file_identifier_ << "\"\n";
            ++violations_;
        }
    }

    const fb::Parser& old_;
    const fb::Parser& new_;
    std::string new_path_;
    int violations_ = 0;
};

// Parses PATH, with its own directory on the include path.
bool load(const std::string& path, fb::Parser& parser) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        std::cerr << path << ": cannot read\n";
        return false;
    }
    std::ostringstream text;
    text << in.rdbuf();
    const std::string dir = std::filesystem::path(path).parent_path().string();
    const char* includes[] = {dir.empty() ? "." : dir.c_str(), nullptr};
    if (!parser.Parse(text.str().c_str(), includes, path.c_str())) {
        std::cerr << path << ": does not parse: " << parser.error_ << "\n";
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "Usage: schema_evolution OLD.fbs NEW.fbs\n"
                     "Checks that NEW only appends to OLD (fields, enum values, types) and deletes,\n"
                     "reorders or retypes nothing; prints one line per violation.\n"
                     "Exit status: 0 OK, 1 violations, 2 usage error or a schema that does not parse.\n";
        return 2;
    }
    fb::Parser old_schema;
    fb::Parser new_schema;
    if (!load(argv[1], old_schema) || !load(argv[2], new_schema)) return 2;
    return Checker(old_schema, new_schema, argv[2]).run();
}
