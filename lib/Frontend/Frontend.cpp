#include "brdf/Frontend.h"
#include "ParseContext.h"
#include "Parser.h"
#include "Lexer.h"
#include "Sema.h"
#include "brdf/IRVerifier.h"
#include <algorithm>
#include <cstdio>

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
  // A binary file would give one "unexpected byte" per byte: say it once.
  const std::string &text = source.text();
  size_t sample = std::min<size_t>(text.size(), 65536), unprintable = 0, first = std::string::npos;
  for (size_t i = 0; i < sample; ++i) {
    unsigned char c = (unsigned char)text[i];
    if (c == 0 || c >= 0x7f || (c < 0x20 && c != '\n' && c != '\t' && c != '\r' && c != '\f' && c != '\v')) {
      ++unprintable;
      if (first == std::string::npos)
        first = i;
    }
  }
  if (unprintable > 0 && (unprintable * 10 > sample || text.find('\0') != std::string::npos)) {
    uint32_t line = 1, column = 1;
    for (size_t i = 0; i < first; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", (unsigned char)text[first]);
    diags.error(SourceLocation{line, column}, std::string("this is a binary file, not a BRDF source (byte ") + byte +
                                                  "); a BRDF source is plain ASCII text");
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
  Sema sema(ctx.program, source, diags, *f);
  sema.setQuietImplicitParams(diags.hasErrors());
  sema.setLinesToSkip(&ctx.linesWithSyntaxErrors);
  sema.run(options);
  if (diags.hasErrors())
    return nullptr;
  for (const VerifierError &problem : verifyFunction(*f))
    diags.error(SourceRange(), "internal error: the frontend built invalid IR: " + problem.message);
  if (diags.hasErrors())
    return nullptr;
  return f;
}

} // namespace brdf
