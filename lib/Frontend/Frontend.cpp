#include "brdf/Frontend.h"
#include "ParseContext.h"
#include "Parser.h"
#include "Lexer.h"
#include "Sema.h"
#include "brdf/IRVerifier.h"

namespace brdf {

void parseSource(ParseContext &ctx) {
  yyscan_t scanner = nullptr;
  brdfyylex_init_extra(&ctx, &scanner);
  const std::string &text = ctx.source.text();
  YY_BUFFER_STATE buffer = brdfyy_scan_bytes(text.data(), int(text.size()), scanner);
  brdfyyparse(scanner, ctx);
  brdfyy_delete_buffer(buffer, scanner);
  brdfyylex_destroy(scanner);
}

std::unique_ptr<Function> compileSource(const SourceBuffer &source, DiagnosticEngine &diags,
                                        const FrontendOptions &options) {
  if (source.text().size() > size_t(1) << 30) {
    diags.error(SourceRange(), "the source is larger than 1 GiB");
    return nullptr;
  }
  ParseContext ctx(source, diags);
  parseSource(ctx);
  auto f = std::make_unique<Function>();
  if (diags.tooManyErrors()) {
    diags.error(SourceRange(), "too many errors; stopping");
    return nullptr;
  }
  // Sema runs even after syntax errors: the statements that parsed still
  // get their own diagnostics in the same run.
  Sema(ctx.program, source, diags, *f).run(options);
  if (diags.hasErrors())
    return nullptr;
  for (const std::string &problem : verifyFunction(*f))
    diags.error(SourceRange(), "internal error: the frontend built invalid IR: " + problem);
  if (diags.hasErrors())
    return nullptr;
  return f;
}

} // namespace brdf
