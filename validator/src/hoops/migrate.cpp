// The migration pipeline. Decisions beyond migrate.h:
//   - Container detection comes first, so that an HSF file whose header
//     happens to be text is still searched rather than tokenized whole.
//   - The block of a container becomes a source of its own: positions in it
//     are line:col of the XML a user can extract and read, not of the binary.
#include "hsfanim/hoops/migrate.h"

#include <memory>

#include "hsfanim/hoops/hsf.h"
#include "rewrite.h"
#include "writer.h"

namespace hsfanim::hoops {

std::optional<Migration> migrate(std::string_view bytes, const std::string& display_name,
                                 const MigrateOptions& options, diag::DiagnosticSink& sink) {
    using diag::Code;
    using diag::Location;
    if (bytes.size() > options.max_file_size) {
        sink.report(Code::LIMIT_FILE_SIZE, Location::file(std::make_shared<const diag::SourceFile>(display_name, "")),
                    {std::to_string(bytes.size()), std::to_string(options.max_file_size)});
        return std::nullopt;
    }
    // Findings about the file as a whole name it, without showing its bytes.
    const auto whole = std::make_shared<const diag::SourceFile>(display_name, std::string());
    Migration out;
    std::shared_ptr<const diag::SourceFile> source;
    if (is_container(bytes)) {
        out.from_container = true;
        const auto block = find_animation_block(bytes);
        if (!block) {
            sink.report(Code::HOOPS_NO_ANIMDEF, Location::file(whole),
                        {"HOOPS embeds animation data as an XML block containing '<Animdef', and there is none"});
            return std::nullopt;
        }
        const std::string name = display_name + "@" + std::to_string(block->offset);
        source = std::make_shared<const diag::SourceFile>(name, std::string(bytes.substr(block->offset, block->size)));
        sink.report(Code::MIGRATE_HSF_BLOCK, Location::at(source, 0),
                    {std::to_string(block->offset), std::to_string(block->size)});
    } else {
        source = std::make_shared<const diag::SourceFile>(display_name, std::string(bytes));
    }
    auto doc = parse_dialect(source, options.dialect, sink);
    if (!doc) return std::nullopt;
    if (!rewrite(*doc, sink)) return std::nullopt;
    if (!check_writable(*doc, sink)) return std::nullopt;
    out.xml = write_xml(*doc);
    return out;
}

}  // namespace hsfanim::hoops
