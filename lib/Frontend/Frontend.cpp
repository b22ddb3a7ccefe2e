#include "brdf/Frontend.h"
#include "brdf/Limits.h"
#include "ParseContext.h"
#include "Parser.h"
#include "Lexer.h"
#include "Sema.h"
#include "brdf/FrameDependence.h"
#include "brdf/IRVerifier.h"
#include "brdf/Utf8.h"
#include <algorithm>
#include <cstdio>

namespace brdf {

namespace {
// The offset of the first NUL (a binary file) or of the first byte that is
// not part of a well-formed UTF-8 character; npos when there is none.
size_t firstInvalidUtf8(std::string_view text) {
  size_t nul = text.find('\0');
  return nul != std::string_view::npos ? nul : findInvalidUtf8(text);
}

char32_t decodeUtf8(std::string_view s) {
  unsigned char c = (unsigned char)s[0];
  if (c < 0x80)
    return c;
  unsigned length = (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : 4;
  char32_t code = c & (0x3F >> (length - 1));
  for (unsigned k = 1; k < length && k < s.size(); ++k)
    code = code << 6 | ((unsigned char)s[k] & 0x3F);
  return code;
}
} // namespace

std::string describeUnexpectedCharacter(std::string_view utf8) {
  struct Spelling {
    char32_t code;
    const char *ascii;
  };
  // What a paper's or a word processor's character means in this language.
  static const Spelling kAscii[] = {
      {0x00D7, "*"},  {0x22C5, "·' or '."}, {0x2219, "·' or '."}, {0x2212, "-"},  {0x2013, "-"},
      {0x00F7, "/"},  {0x2215, "/"},        {0x2264, "<="},       {0x2265, ">="}, {0x2260, "!="},
      {0x201C, "\""}, {0x201D, "\""},       {0x00A0, " "},        {0x00B9, "^1"}, {0x2074, "^4"},
      {0x2227, "&&"}, {0x2228, "||"},       {0x00AC, "!"},        {0x221E, "1e308"},
  };
  char32_t code = decodeUtf8(utf8);
  char hex[16];
  std::snprintf(hex, sizeof hex, "U+%04X", unsigned(code));
  std::string what = "unexpected character '" + std::string(utf8) + "' (" + hex + ")";
  for (const Spelling &s : kAscii)
    if (s.code == code)
      return what + "; write '" + s.ascii + "'";
  return what + "; the non-ASCII characters the language reads are Greek letters in names, "
                "π, ·, ², ³ and √";
}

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
  diags.setWarningPolicy(options.warnings);
  if (!checkSourceLimits(source, diags))
    return nullptr;
  // The source is UTF-8 (language.md): a NUL byte says it is a binary
  // file, and any byte that does not decode is one error at that byte,
  // whatever the file's length.
  const std::string &text = source.text();
  if (size_t bad = firstInvalidUtf8(text); bad != std::string::npos) {
    uint32_t line = 1, column = 1;
    for (size_t i = 0; i < bad; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", (unsigned char)text[bad]);
    diags.error(SourceLocation{line, column},
                text.find('\0') != std::string::npos
                    ? std::string("this is a binary file, not a BRDF source (byte ") + byte + "); a BRDF source is UTF-8 text"
                    : std::string("byte ") + byte + " is not UTF-8; a BRDF source is UTF-8 text (save it as UTF-8)");
    return nullptr;
  }
  ParseContext ctx(source, diags);
  // A guess at the node count (a node takes at least a byte of source, a
  // typical one three or four), so that a large source does not move every
  // node each time the vector doubles; capped so that a hostile 64 MiB
  // source reserves no more than the limits let it use.
  ctx.program.nodes.reserve(std::min(text.size() / 3 + 16, kMaxInstructions));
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
  if (f->params.size() > kMaxParameters) {
    diags.error(f->params[kMaxParameters].loc, "this is parameter number " + std::to_string(kMaxParameters + 1) +
                                                   "; the limit is " + std::to_string(kMaxParameters) +
                                                   " (docs/reliability.md)");
    return nullptr;
  }
  if (f->body.size() > kMaxInstructions) {
    diags.error(SourceRange(), "the BRDF lowers to " + std::to_string(f->body.size()) +
                                   " IR instructions; the limit is " + std::to_string(kMaxInstructions) +
                                   " (docs/reliability.md)");
    return nullptr;
  }
  f->tangentFrame = needsTangentFrame(*f); // before the verifier, which checks reads of T and B against it
  for (const VerifierError &problem : verifyFunction(*f))
    diags.error(SourceRange(), "internal error: the frontend built invalid IR: " + problem.message);
  if (diags.hasErrors())
    return nullptr;
  return f;
}

} // namespace brdf
