/* The BRDF language's scanner (language.md, "Lexical structure").
   Newlines end statements except inside ( ) and [ ], so formulas wrap. */
%top{
#include "Parser.h"
#define YYSTYPE BRDFYYSTYPE
#define YYLTYPE BRDFYYLTYPE
}

%{
#include "ParseContext.h"
#include <cerrno>
#include <cstdlib>
#include <string>

using brdf::ParseContext;

#define YY_USER_ACTION                                   \
  yylloc->first_line = yylloc->last_line = int(yyextra->line); \
  yylloc->first_column = int(yyextra->column);           \
  yyextra->column += uint32_t(yyleng);                   \
  yylloc->last_column = int(yyextra->column);

static void newline(ParseContext *ctx) {
  ++ctx->line;
  ctx->column = 1;
}

// Whether the token just returned ends an operand: a bar after one closes
// |x|, a bar elsewhere opens one (language.md v1.2).
static bool endsOperand(int token) {
  return token == NUMBER || token == IDENT || token == ')' || token == ']' || token == BAR_CLOSE;
}
#define RETURN(token) return yyextra->previousToken = (token)

// `|` or `‖` (bar = 1 or 2): opens an absolute value or a norm at the start
// of an operand, closes the innermost one of its kind after an operand.
static int bar(ParseContext *ctx, int kind, const BRDFYYLTYPE *loc);

static brdf::SourceLocation startOf(const BRDFYYLTYPE *loc) {
  return {uint32_t(loc->first_line), uint32_t(loc->first_column)};
}
static brdf::SourceRange rangeOf(const BRDFYYLTYPE *loc) {
  return {startOf(loc), {uint32_t(loc->last_line), uint32_t(loc->last_column)}};
}
%}

%option reentrant bison-bridge bison-locations
%option prefix="brdfyy"
%option extra-type="brdf::ParseContext *"
%option noyywrap nounput noinput never-interactive 8bit nodefault
%option warn

%x ALLOW_NAMES

DIGITS   [0-9]+
EXPONENT [eE][+-]?[0-9]+
/* Greek letters in UTF-8 (U+0391..U+03C9 and the variant forms papers use),
   except pi, which is the constant. brdf/Identifier.h spells them in ASCII. */
GREEK    \xCE[\x91-\xA1\xA3-\xA9\xB1-\xBF]|\xCF[\x81-\x89\x91\x95\xB5]
LETTER   [A-Za-z_]|{GREEK}
UTF8     [\xC2-\xF4][\x80-\xBF]+

%%
                          /* `x²` reads as x ^ 2: the '^' was returned, the 2 is next. */
                          if (yyextra->pendingExponent) {
                            yylval->number = yyextra->pendingExponent;
                            yyextra->pendingExponent = 0;
                            RETURN(NUMBER);
                          }

[ \t\r\f\v]+              { }
"#"[^\n]*                 { }
"//"[^\n]*                { }
"\\"\r?\n                 { newline(yyextra); }
\n                        {
                            bool inside = !yyextra->openBrackets.empty();
                            newline(yyextra);
                            if (!inside)
                              RETURN(NEWLINE);
                          }
";"                       { RETURN(SEMICOLON); }

{DIGITS}("."[0-9]*)?{EXPONENT}? |
"."{DIGITS}{EXPONENT}?    {
                            errno = 0;
                            double v = std::strtod(yytext, nullptr);
                            if (errno == ERANGE && (v > 1 || v < -1)) {
                              yyextra->diags.error(rangeOf(yylloc), std::string("the number '") + yytext +
                                                   "' is too large for double precision (the largest is about 1.8e308)");
                              yyextra->lexerReportedError = true;
                            } else if (errno == ERANGE && v == 0) {
                              yyextra->diags.warning(brdf::Warning::LiteralUnderflow, rangeOf(yylloc), std::string("the number '") + yytext +
                                                     "' is too small for double precision and becomes 0");
                            }
                            yylval->number = v;
                            RETURN(NUMBER);
                          }

"param"                   { RETURN(PARAM); }
"color"                   { RETURN(COLOR); }
"bool"                    { RETURN(BOOL); }
"true"                    { RETURN(TRUE); }
"false"                   { RETURN(FALSE); }
"in"                      { RETURN(IN); }
"if"                      { RETURN(IF); }
"then"                    { RETURN(THEN); }
"else"                    { RETURN(ELSE); }

"\xEF\xBB\xBF"            {
                            // A byte-order mark is ignored at the start of the file.
                            if (yylloc->first_line != 1 || yylloc->first_column != 1) {
                              yyextra->diags.error(rangeOf(yylloc), "a byte-order mark (U+FEFF) in the middle of the file");
                              yyextra->lexerReportedError = true;
                              yyextra->linesWithSyntaxErrors.insert(yyextra->line);
                              return BAD_TOKEN;
                            }
                          }
"\xCF\x80"                { yylval->string = yyextra->addString("pi"); RETURN(IDENT); /* π */ }
"\xC2\xB7"                { RETURN('.'); /* · the dot operator, N·H */ }
"\xC2\xB2"                { yyextra->pendingExponent = 2; RETURN('^'); /* ² */ }
"\xC2\xB3"                { yyextra->pendingExponent = 3; RETURN('^'); /* ³ */ }
"\xE2\x88\x9A"            { RETURN(SQRT_SIGN); /* √ */ }
"\xE2\x80\x96"            { return bar(yyextra, 2, yylloc); /* ‖ */ }

{LETTER}({LETTER}|[0-9])* { yylval->string = yyextra->addString(yytext); RETURN(IDENT); }
"@allow"                  {
                            // Its argument is a warning's name, hyphens and all.
                            yylval->string = yyextra->addString("allow");
                            BEGIN(ALLOW_NAMES);
                            RETURN(DIRECTIVE);
                          }
<ALLOW_NAMES>[ \t]+       { }
<ALLOW_NAMES>[A-Za-z0-9_-]+ {
                            yylval->string = yyextra->addString(yytext);
                            RETURN(WARNING_NAME);
                          }
<ALLOW_NAMES>","          { RETURN(','); }
<ALLOW_NAMES>(.|\n)       { yyextra->column -= uint32_t(yyleng); yyless(0); BEGIN(INITIAL); }
"@"[A-Za-z_][A-Za-z0-9_]* { yylval->string = yyextra->addString(yytext + 1); RETURN(DIRECTIVE); }

\"[^"\n]*\"               {
                            yylval->string = yyextra->addString(std::string(yytext + 1, yyleng - 2));
                            RETURN(STRING);
                          }
\"[^"\n]*                 {
                            yyextra->diags.error(rangeOf(yylloc), "this string has no closing '\"' on its line");
                            yyextra->lexerReportedError = true;
                            yyextra->linesWithSyntaxErrors.insert(yyextra->line);
                            RETURN(BAD_TOKEN);
                          }

"("                       { yyextra->openBrackets.push_back(startOf(yylloc)); RETURN('('); }
"["                       { yyextra->openBrackets.push_back(startOf(yylloc)); RETURN('['); }
")"                       { if (!yyextra->openBrackets.empty()) yyextra->openBrackets.pop_back(); RETURN(')'); }
"]"                       { if (!yyextra->openBrackets.empty()) yyextra->openBrackets.pop_back(); RETURN(']'); }

"<="                      { RETURN(LE); }
">="                      { RETURN(GE); }
"=="                      { RETURN(EQ); }
"!="                      { RETURN(NE); }
"&&"                      { RETURN(ANDAND); }
"||"                      {
                            // Between operands, logical or; where an operand
                            // starts (||v||), or closing two nested bars
                            // (|a - |b||), two bars.
                            bool twoBars = !endsOperand(yyextra->previousToken) ||
                                           (yyextra->openBars.size() >= 2 && yyextra->openBars.back() == 1 &&
                                            yyextra->openBars[yyextra->openBars.size() - 2] == 1);
                            if (!twoBars)
                              RETURN(OROR);
                            yyless(1);
                            yylloc->last_column = yylloc->first_column + 1;
                            yyextra->column = uint32_t(yylloc->last_column);
                            return bar(yyextra, 1, yylloc);
                          }
"|"                       { return bar(yyextra, 1, yylloc); }
[-+*/^.,=<>!?:]           { RETURN(yytext[0]); }

{UTF8}                    {
                            // Input is valid UTF-8 (Frontend.cpp checks it first): a
                            // character that is not part of the language.
                            std::string what = brdf::describeUnexpectedCharacter(std::string_view(yytext, yyleng));
                            yyextra->diags.error(rangeOf(yylloc), what);
                            yyextra->lexerReportedError = true;
                            yyextra->linesWithSyntaxErrors.insert(yyextra->line);
                            if (yyextra->diags.tooManyErrors())
                              return 0;
                            RETURN(BAD_TOKEN);
                          }

.                         {
                            unsigned char c = (unsigned char)yytext[0];
                            std::string what;
                            if (c >= 0x20 && c < 0x7f) {
                              what = std::string("unexpected character '") + char(c) + "'";
                              if (c == '%')
                                what += "; there is no remainder operator";
                              else if (c == '&')
                                what += "; did you mean '&&'?";
                            } else {
                              char buf[8];
                              std::snprintf(buf, sizeof buf, "0x%02X", c);
                              what = std::string("unexpected byte ") + buf +
                                     " (a BRDF source is UTF-8 text)";
                            }
                            yyextra->diags.error(rangeOf(yylloc), what);
                            yyextra->lexerReportedError = true;
                            yyextra->linesWithSyntaxErrors.insert(yyextra->line);
                            if (yyextra->diags.tooManyErrors())
                              return 0;
                            RETURN(BAD_TOKEN);
                          }

<*><<EOF>>                {
                            // The last line needs no newline: end it for the grammar.
                            if (!yyextra->sentFinalNewline) {
                              yyextra->sentFinalNewline = true;
                              yylloc->first_line = yylloc->last_line = int(yyextra->line);
                              yylloc->first_column = yylloc->last_column = int(yyextra->column);
                              RETURN(END_OF_INPUT_LINE);
                            }
                            return 0;
                          }

%%

static int bar(ParseContext *ctx, int kind, const BRDFYYLTYPE *loc) {
  if (!endsOperand(ctx->previousToken)) {
    ctx->openBars.push_back(kind);
    ctx->openBrackets.push_back(startOf(loc)); // newlines inside do not end the statement
    return ctx->previousToken = BAR_OPEN;
  }
  if (!ctx->openBars.empty() && ctx->openBars.back() == kind) {
    ctx->openBars.pop_back();
    if (!ctx->openBrackets.empty())
      ctx->openBrackets.pop_back();
    return ctx->previousToken = BAR_CLOSE;
  }
  std::string spelling = kind == 1 ? "|" : "\xE2\x80\x96";
  std::string message = ctx->openBars.empty()
                            ? "'" + spelling + "' after an operand, with no '" + spelling +
                                  "' open: |x| is abs(x) (or length(x) for a vec3); logical or is '||'"
                            : "this '" + spelling + "' does not close the innermost bar, which is a '" +
                                  std::string(ctx->openBars.back() == 1 ? "|" : "\xE2\x80\x96") + "'";
  ctx->diags.error(rangeOf(loc), message);
  ctx->lexerReportedError = true;
  ctx->linesWithSyntaxErrors.insert(ctx->line);
  return ctx->previousToken = BAD_TOKEN;
}
