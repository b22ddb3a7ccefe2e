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
                            return NUMBER;
                          }

[ \t\r\f\v]+              { }
"#"[^\n]*                 { }
"//"[^\n]*                { }
"\\"\r?\n                 { newline(yyextra); }
\n                        {
                            bool inside = !yyextra->openBrackets.empty();
                            newline(yyextra);
                            if (!inside)
                              return NEWLINE;
                          }
";"                       { return SEMICOLON; }

{DIGITS}("."[0-9]*)?{EXPONENT}? |
"."{DIGITS}{EXPONENT}?    {
                            errno = 0;
                            double v = std::strtod(yytext, nullptr);
                            if (errno == ERANGE && (v > 1 || v < -1)) {
                              yyextra->diags.error(rangeOf(yylloc), std::string("the number '") + yytext +
                                                   "' is too large for double precision (the largest is about 1.8e308)");
                              yyextra->lexerReportedError = true;
                            } else if (errno == ERANGE && v == 0) {
                              yyextra->diags.warning(rangeOf(yylloc), std::string("the number '") + yytext +
                                                     "' is too small for double precision and becomes 0");
                            }
                            yylval->number = v;
                            return NUMBER;
                          }

"param"                   { return PARAM; }
"color"                   { return COLOR; }
"bool"                    { return BOOL; }
"true"                    { return TRUE; }
"false"                   { return FALSE; }
"in"                      { return IN; }
"pi"                      { return PI; }

"\xEF\xBB\xBF"            {
                            // A byte-order mark is ignored at the start of the file.
                            if (yylloc->first_line != 1 || yylloc->first_column != 1) {
                              yyextra->diags.error(rangeOf(yylloc), "a byte-order mark (U+FEFF) in the middle of the file");
                              yyextra->lexerReportedError = true;
                              yyextra->linesWithSyntaxErrors.insert(yyextra->line);
                              return BAD_TOKEN;
                            }
                          }
"\xCF\x80"                { return PI; /* π */ }
"\xC2\xB7"                { return '.'; /* · the dot operator, N·H */ }
"\xC2\xB2"                { yyextra->pendingExponent = 2; return '^'; /* ² */ }
"\xC2\xB3"                { yyextra->pendingExponent = 3; return '^'; /* ³ */ }
"\xE2\x88\x9A"            { return SQRT_SIGN; /* √ */ }

{LETTER}({LETTER}|[0-9])* { yylval->string = yyextra->addString(yytext); return IDENT; }
"@"[A-Za-z_][A-Za-z0-9_]* { yylval->string = yyextra->addString(yytext + 1); return DIRECTIVE; }

\"[^"\n]*\"               {
                            yylval->string = yyextra->addString(std::string(yytext + 1, yyleng - 2));
                            return STRING;
                          }
\"[^"\n]*                 {
                            yyextra->diags.error(rangeOf(yylloc), "this string has no closing '\"' on its line");
                            yyextra->lexerReportedError = true;
                            yyextra->linesWithSyntaxErrors.insert(yyextra->line);
                            return BAD_TOKEN;
                          }

"("                       { yyextra->openBrackets.push_back(startOf(yylloc)); return '('; }
"["                       { yyextra->openBrackets.push_back(startOf(yylloc)); return '['; }
")"                       { if (!yyextra->openBrackets.empty()) yyextra->openBrackets.pop_back(); return ')'; }
"]"                       { if (!yyextra->openBrackets.empty()) yyextra->openBrackets.pop_back(); return ']'; }

"<="                      { return LE; }
">="                      { return GE; }
"=="                      { return EQ; }
"!="                      { return NE; }
"&&"                      { return ANDAND; }
"||"                      { return OROR; }
[-+*/^.,=<>!?:]           { return yytext[0]; }

{UTF8}                    {
                            // Input is valid UTF-8 (Frontend.cpp checks it first): a
                            // character that is not part of the language.
                            std::string what = brdf::describeUnexpectedCharacter(std::string_view(yytext, yyleng));
                            yyextra->diags.error(rangeOf(yylloc), what);
                            yyextra->lexerReportedError = true;
                            yyextra->linesWithSyntaxErrors.insert(yyextra->line);
                            if (yyextra->diags.tooManyErrors())
                              return 0;
                            return BAD_TOKEN;
                          }

.                         {
                            unsigned char c = (unsigned char)yytext[0];
                            std::string what;
                            if (c >= 0x20 && c < 0x7f) {
                              what = std::string("unexpected character '") + char(c) + "'";
                              if (c == '%')
                                what += "; there is no remainder operator";
                              else if (c == '|' || c == '&')
                                what += std::string("; did you mean '") + char(c) + char(c) + "'?";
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
                            return BAD_TOKEN;
                          }

<<EOF>>                   {
                            // The last line needs no newline: end it for the grammar.
                            if (!yyextra->sentFinalNewline) {
                              yyextra->sentFinalNewline = true;
                              yylloc->first_line = yylloc->last_line = int(yyextra->line);
                              yylloc->first_column = yylloc->last_column = int(yyextra->column);
                              return END_OF_INPUT_LINE;
                            }
                            return 0;
                          }

%%
