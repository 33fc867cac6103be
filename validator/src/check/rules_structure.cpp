// Structure rules S1-S4 (check.h): the root, element placement, unknown and
// foreign names. The reader records what it skipped; these rules judge it.
#include "hsfanim/model/vocabulary.h"
#include "rules.h"
#include "suggest.h"

namespace hsfanim::check {

using diag::Code;

void check_structure(const Context& ctx) {
    const model::Document& doc = ctx.doc;
    if (doc.root_name != "Animdef" && doc.root_name != "BehaviorManager") {
        ctx.report(Code::ROOT_ELEMENT, doc.root_at, {doc.root_name}, "/" + doc.root_name);
    }
    const std::vector<std::string> elements = model::to_strings(model::element_names());
    for (const model::Stray& s : doc.strays) {
        switch (s.what) {
            case model::Stray::What::unknown_element:
                ctx.report(Code::UNKNOWN_ELEMENT, s.at, {s.name, did_you_mean(s.name, elements)}, s.path);
                break;
            case model::Stray::What::unknown_attribute:
                ctx.report(Code::UNKNOWN_ATTRIBUTE, s.at,
                           {s.name, s.parent,
                            did_you_mean(s.name, model::to_strings(model::attribute_names(s.parent)))},
                           s.path);
                break;
            case model::Stray::What::foreign_element:
                ctx.report(Code::FOREIGN_ELEMENT, s.at, {s.name}, s.path);
                break;
            case model::Stray::What::misplaced_element:
                ctx.report(Code::ELEMENT_PLACEMENT, s.at,
                           {s.name, s.parent, std::string(model::placement_hint(s.name))}, s.path);
                break;
        }
    }
}

}  // namespace hsfanim::check
