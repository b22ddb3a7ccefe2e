/* The BRDF language's grammar: the seed paper's Grammar 1 (statements
   `variable = expression` and bare expressions; + - * /; the calls min max
   pow fresnel dot and the unary functions) with language.md's extensions. */
%require "3.6"
%define api.pure full
%define api.prefix {brdfyy}
%define parse.error custom
%locations
%param {void *scanner}
%parse-param {brdf::ParseContext &ctx}

%code requires {
#include "ParseContext.h"
}

%code provides {
int brdfyylex(BRDFYYSTYPE *yylval, BRDFYYLTYPE *yylloc, void *scanner);
}

%code {
#include <string>
#include <utility>

using brdf::ast::Node;
using brdf::ast::NodeKind;
using brdf::ast::Op;
using brdf::ast::Stmt;
using brdf::ast::StmtKind;

// Deep nesting is legal (100 000 parentheses compile); the parser's stack
// lives on the heap, so only this bound stops it.
#define YYMAXDEPTH 2000000
#define YYINITDEPTH 256

static brdf::SourceLocation beginOf(const BRDFYYLTYPE &l) {
  return {uint32_t(l.first_line), uint32_t(l.first_column)};
}
static brdf::SourceLocation endOf(const BRDFYYLTYPE &l) {
  return {uint32_t(l.last_line), uint32_t(l.last_column)};
}
static brdf::SourceRange rangeOf(const BRDFYYLTYPE &l) { return {beginOf(l), endOf(l)}; }

static void brdfyyerror(BRDFYYLTYPE *loc, void *, brdf::ParseContext &ctx, const char *message) {
  std::string m = message;
  if (m == "memory exhausted")
    m = "the expression is nested too deeply for the parser (more than 2 000 000 levels)";
  ctx.diags.error(rangeOf(*loc), m);
}

static int leaf(brdf::ParseContext &ctx, NodeKind kind, const BRDFYYLTYPE &loc) {
  Node n{kind};
  n.range = rangeOf(loc);
  n.opLoc = beginOf(loc);
  return ctx.addNode(std::move(n));
}

static brdf::SourceRange spanOf(brdf::ParseContext &ctx, int first, int last) {
  return {ctx.program.nodes[first].range.begin, ctx.program.nodes[last].range.end};
}

static int unary(brdf::ParseContext &ctx, Op op, const BRDFYYLTYPE &opLoc, int operand) {
  Node n{NodeKind::Unary, op};
  n.children = {operand};
  n.opLoc = beginOf(opLoc);
  n.range = {beginOf(opLoc), ctx.program.nodes[operand].range.end};
  return ctx.addNode(std::move(n));
}

static int binary(brdf::ParseContext &ctx, Op op, int lhs, const BRDFYYLTYPE &opLoc, int rhs) {
  Node n{NodeKind::Binary, op};
  n.children = {lhs, rhs};
  n.opLoc = beginOf(opLoc);
  n.range = spanOf(ctx, lhs, rhs);
  return ctx.addNode(std::move(n));
}

static bool isComparison(Op op) {
  return op == Op::Lt || op == Op::Le || op == Op::Gt || op == Op::Ge || op == Op::Eq || op == Op::Ne;
}

// `a < b <= c` means `a < b && b <= c` with b computed once (language.md
// v1.2): a comparison whose left side is an unparenthesised comparison (or
// chain) compares that comparison's right operand.
static int comparison(brdf::ParseContext &ctx, Op op, int lhs, const BRDFYYLTYPE &opLoc, int rhs) {
  const Node &l = ctx.program.nodes[lhs];
  bool chains = !l.parenthesized && l.kind == NodeKind::Binary && (isComparison(l.op) || l.chain);
  if (!chains)
    return binary(ctx, op, lhs, opLoc, rhs);
  int lastComparison = l.chain ? l.children[1] : lhs;
  int middle = ctx.program.nodes[lastComparison].children[1];
  if (ctx.program.nodes[middle].kind == NodeKind::Shared)
    middle = ctx.program.nodes[middle].children[0];
  Node shared{NodeKind::Shared};
  shared.children = {middle};
  shared.range = ctx.program.nodes[middle].range;
  shared.opLoc = ctx.program.nodes[middle].opLoc;
  int again = ctx.addNode(std::move(shared));
  int next = binary(ctx, op, again, opLoc, rhs);
  int both = binary(ctx, Op::And, lhs, opLoc, next);
  ctx.program.nodes[both].chain = true;
  return both;
}

static void addStmt(brdf::ParseContext &ctx, Stmt s) { ctx.program.stmts.push_back(std::move(s)); }
}

%union {
  double number;
  int string; // index into ctx.strings
  int node;   // index into ctx.program.nodes
  int list;   // index into ctx.lists
}

%token <number> NUMBER "number"
%token <string> IDENT "identifier"
%token <string> DIRECTIVE "directive"
%token <string> STRING "string"
%token PARAM "'param'" COLOR "'color'" BOOL "'bool'" TRUE "'true'" FALSE "'false'"
%token IN "'in'" IF "'if'" THEN "'then'" ELSE "'else'"
%token BAR_OPEN "'|'" BAR_CLOSE "closing '|'"
%token <string> WARNING_NAME "warning name"
%token LE "'<='" GE "'>='" EQ "'=='" NE "'!='" ANDAND "'&&'" OROR "'||'"
%token NEWLINE "end of line" SEMICOLON "';'" END_OF_INPUT_LINE "end of file"
%token BAD_TOKEN "invalid token"
%token SQRT_SIGN "'√'"

%type <node> expr primary
%type <list> args warning_names

%precedence ELSE   /* if c then a else b + d: the else branch takes the rest */
%right '?' ':'
%left OROR
%left ANDAND
%left '<' LE '>' GE EQ NE
%left '+' '-'
%left '*' '/'
%precedence UNARY
%right '^'
%left '.'
%precedence SQRT_SIGN   /* √x[0] is √(x[0]) */
%precedence '['

%%

program
  : lines
  ;

lines
  : %empty
  | lines line
  ;

line
  : end
  | statement end
  | error end { yyerrok; }
  ;

end
  : NEWLINE
  | SEMICOLON
  | END_OF_INPUT_LINE
  ;

statement
  : DIRECTIVE {
      Stmt s{StmtKind::Directive};
      s.name = ctx.strings[$1];
      s.nameRange = s.range = rangeOf(@1);
      addStmt(ctx, std::move(s));
    }
  | DIRECTIVE warning_names {
      Stmt s{StmtKind::Directive};
      s.name = ctx.strings[$1];
      s.nameRange = rangeOf(@1);
      s.range = {beginOf(@1), endOf(@2)};
      for (int word : ctx.lists[$2])
        s.functionParams.push_back(ctx.strings[size_t(word)]);
      s.functionParamRanges = std::move(ctx.pendingWordRanges);
      ctx.pendingWordRanges.clear();
      addStmt(ctx, std::move(s));
    }
  | DIRECTIVE STRING {
      Stmt s{StmtKind::Directive};
      s.name = ctx.strings[$1];
      s.nameRange = rangeOf(@1);
      s.text = ctx.strings[$2];
      s.hasText = true;
      s.range = {beginOf(@1), endOf(@2)};
      addStmt(ctx, std::move(s));
    }
  | PARAM IDENT param_type '=' expr param_range {
      Stmt s{StmtKind::Param};
      s.name = ctx.strings[$2];
      s.nameRange = rangeOf(@2);
      s.expr = $5;
      s.range = {beginOf(@1), endOf(@5)};
      if (ctx.pendingType >= 0) {
        s.typeName = ctx.strings[ctx.pendingType];
        s.typeRange = ctx.pendingTypeRange;
      }
      s.rangeMin = ctx.pendingRangeMin;
      s.rangeMax = ctx.pendingRangeMax;
      ctx.pendingType = ctx.pendingRangeMin = ctx.pendingRangeMax = -1;
      addStmt(ctx, std::move(s));
    }
  | expr '=' expr {
      Stmt s{StmtKind::Assign};
      s.expr = $3;
      s.range = spanOf(ctx, $1, $3);
      const Node &lhs = ctx.program.nodes[$1];
      s.nameRange = lhs.range;
      if (lhs.kind == NodeKind::Name) {
        s.name = lhs.name;
      } else if (lhs.kind == NodeKind::Call) {
        s.kind = StmtKind::FunctionDef;
        s.name = lhs.name;
        s.nameRange = {lhs.opLoc, {lhs.opLoc.line, uint32_t(lhs.opLoc.column + lhs.name.size())}};
        bool ok = true;
        for (int arg : lhs.children) {
          const Node &a = ctx.program.nodes[arg];
          if (a.kind != NodeKind::Name) {
            ctx.diags.error(a.range, "a function's parameters must be plain names");
            ok = false;
          } else {
            s.functionParams.push_back(a.name);
            s.functionParamRanges.push_back(a.range);
          }
        }
        if (!ok)
          YYERROR;
      } else {
        ctx.diags.error(lhs.range, "the left side of '=' must be a variable name, or "
                                   "a function name with parameters as in 'G1(x) = ...'");
        YYERROR;
      }
      addStmt(ctx, std::move(s));
    }
  | expr {
      Stmt s{StmtKind::Expression};
      s.expr = $1;
      s.range = ctx.program.nodes[$1].range;
      addStmt(ctx, std::move(s));
    }
  ;

warning_names
  : WARNING_NAME {
      ctx.lists.push_back({$1});
      ctx.pendingWordRanges.push_back(rangeOf(@1));
      $$ = int(ctx.lists.size()) - 1;
    }
  | warning_names ',' WARNING_NAME {
      ctx.lists[$1].push_back($3);
      ctx.pendingWordRanges.push_back(rangeOf(@3));
      $$ = $1;
    }
  ;

param_type
  : %empty
  | ':' COLOR { ctx.pendingType = ctx.addString("color"); ctx.pendingTypeRange = rangeOf(@2); }
  | ':' BOOL  { ctx.pendingType = ctx.addString("bool"); ctx.pendingTypeRange = rangeOf(@2); }
  | ':' IDENT { ctx.pendingType = $2; ctx.pendingTypeRange = rangeOf(@2); }
  ;

param_range
  : %empty
  | IN '[' expr ',' expr ']' { ctx.pendingRangeMin = $3; ctx.pendingRangeMax = $5; }
  ;

expr
  : primary
  | expr '+' expr   { $$ = binary(ctx, Op::Add, $1, @2, $3); }
  | expr '-' expr   { $$ = binary(ctx, Op::Sub, $1, @2, $3); }
  | expr '*' expr   { $$ = binary(ctx, Op::Mul, $1, @2, $3); }
  | expr '/' expr   { $$ = binary(ctx, Op::Div, $1, @2, $3); }
  | expr '^' expr   { $$ = binary(ctx, Op::Pow, $1, @2, $3); }
  | expr '.' expr   { $$ = binary(ctx, Op::DotProduct, $1, @2, $3); }
  | expr '<' expr   { $$ = comparison(ctx, Op::Lt, $1, @2, $3); }
  | expr LE expr    { $$ = comparison(ctx, Op::Le, $1, @2, $3); }
  | expr '>' expr   { $$ = comparison(ctx, Op::Gt, $1, @2, $3); }
  | expr GE expr    { $$ = comparison(ctx, Op::Ge, $1, @2, $3); }
  | expr EQ expr    { $$ = comparison(ctx, Op::Eq, $1, @2, $3); }
  | expr NE expr    { $$ = comparison(ctx, Op::Ne, $1, @2, $3); }
  | expr ANDAND expr { $$ = binary(ctx, Op::And, $1, @2, $3); }
  | expr OROR expr  { $$ = binary(ctx, Op::Or, $1, @2, $3); }
  | '-' expr %prec UNARY { $$ = unary(ctx, Op::Neg, @1, $2); }
  | '!' expr %prec UNARY { $$ = unary(ctx, Op::Not, @1, $2); }
  | expr '?' expr ':' expr {
      Node n{NodeKind::Select};
      n.children = {$1, $3, $5};
      n.opLoc = beginOf(@2);
      n.range = spanOf(ctx, $1, $5);
      $$ = ctx.addNode(std::move(n));
    }
  | IF expr THEN expr ELSE expr {
      // The same select as c ? a : b, worded as mathematics is.
      Node n{NodeKind::Select};
      n.children = {$2, $4, $6};
      n.opLoc = beginOf(@1);
      n.range = {beginOf(@1), ctx.program.nodes[$6].range.end};
      $$ = ctx.addNode(std::move(n));
    }
  ;

primary
  : NUMBER  { $$ = leaf(ctx, NodeKind::Number, @1); ctx.program.nodes[$$].number = $1; }
  | TRUE    { $$ = leaf(ctx, NodeKind::Bool, @1); ctx.program.nodes[$$].number = 1; }
  | FALSE   { $$ = leaf(ctx, NodeKind::Bool, @1); ctx.program.nodes[$$].number = 0; }
  | IDENT   { $$ = leaf(ctx, NodeKind::Name, @1); ctx.program.nodes[$$].name = ctx.strings[$1]; }
  | '(' expr ')' {
      $$ = $2;
      // The parentheses belong to the expression's extent, for carets.
      ctx.program.nodes[$$].range = {beginOf(@1), endOf(@3)};
      ctx.program.nodes[$$].parenthesized = true;
    }
  | BAR_OPEN expr BAR_CLOSE {
      Node n{NodeKind::Magnitude};
      n.children = {$2};
      n.opLoc = beginOf(@1);
      n.range = {beginOf(@1), endOf(@3)};
      $$ = ctx.addNode(std::move(n));
    }
  | IDENT '(' args ')' {
      Node n{NodeKind::Call};
      n.name = ctx.strings[$1];
      n.children = std::move(ctx.lists[$3]);
      n.opLoc = beginOf(@1);
      n.range = {beginOf(@1), endOf(@4)};
      $$ = ctx.addNode(std::move(n));
    }
  | IDENT '(' ')' {
      Node n{NodeKind::Call};
      n.name = ctx.strings[$1];
      n.opLoc = beginOf(@1);
      n.range = {beginOf(@1), endOf(@3)};
      $$ = ctx.addNode(std::move(n));
    }
  | SQRT_SIGN primary {
      // √x and √(e), as papers print them: sqrt of the operand that follows.
      Node n{NodeKind::Call};
      n.name = "sqrt";
      n.children = {$2};
      n.opLoc = beginOf(@1);
      n.range = {beginOf(@1), ctx.program.nodes[$2].range.end};
      $$ = ctx.addNode(std::move(n));
    }
  | primary '[' expr ']' {
      Node n{NodeKind::Index};
      n.children = {$1, $3};
      n.opLoc = beginOf(@2);
      n.range = {ctx.program.nodes[$1].range.begin, endOf(@4)};
      $$ = ctx.addNode(std::move(n));
    }
  ;

args
  : expr { ctx.lists.push_back({$1}); $$ = int(ctx.lists.size()) - 1; }
  | args ',' expr { ctx.lists[$1].push_back($3); $$ = $1; }
  ;

%%

static int yyreport_syntax_error(const yypcontext_t *yyctx, void *, brdf::ParseContext &ctx) {
  ctx.linesWithSyntaxErrors.insert(uint32_t(yypcontext_location(yyctx)->first_line));
  if (ctx.lexerReportedError) {
    // The scanner already said what is wrong with this token.
    ctx.lexerReportedError = false;
    return 0;
  }
  if (ctx.diags.tooManyErrors())
    return 0;
  yysymbol_kind_t found = yypcontext_token(yyctx);
  yysymbol_kind_t expected[16];
  int count = yypcontext_expected_tokens(yyctx, expected, 16);
  bool wantsExpression = false, wantsClose = false;
  for (int i = 0; i < count; ++i) {
    wantsExpression |= expected[i] == YYSYMBOL_NUMBER;
    if (std::string(yysymbol_name(expected[i])) == "')'" || std::string(yysymbol_name(expected[i])) == "']'")
      wantsClose = true;
  }
  const BRDFYYLTYPE *where = yypcontext_location(yyctx);
  std::string message = std::string("unexpected ") + yysymbol_name(found);
  if ((found == YYSYMBOL_IDENT || found == YYSYMBOL_NUMBER) && where->first_line == where->last_line) {
    std::string_view line = ctx.source.lineText(uint32_t(where->first_line));
    size_t begin = size_t(where->first_column - 1), length = size_t(where->last_column - where->first_column);
    if (begin + length <= line.size() && length <= 40)
      message += " '" + std::string(line.substr(begin, length)) + "'";
  }
  if (found == YYSYMBOL_YYEOF)
    message = "unexpected end of file";
  // `float x = 1`, `vec3 c = ...`: a declaration from a shading language.
  if (found == YYSYMBOL_IDENT && where->first_line == where->last_line) {
    std::string_view line = ctx.source.lineText(uint32_t(where->first_line));
    std::string_view before = line.substr(0, std::min(line.size(), size_t(where->first_column - 1)));
    while (!before.empty() && (before.back() == ' ' || before.back() == '\t'))
      before.remove_suffix(1);
    size_t start = before.find_last_of(" \t;");
    std::string_view word = before.substr(start == std::string_view::npos ? 0 : start + 1);
    static const char *const kTypes[] = {"float", "vec3", "float3", "int", "double", "half", "const", "uniform",
                                         "auto", "var", "let", "real", "Real"};
    for (const char *type : kTypes)
      if (word == type && word.size() < before.size() + 1) {
        std::string name(line.substr(size_t(where->first_column - 1), size_t(where->last_column - where->first_column)));
        brdf::Diagnostic &d = ctx.diags.error(rangeOf(*where), "the language has no type declarations: '" +
                                                                   std::string(word) + "' is not needed here");
        brdf::DiagnosticEngine::addNote(d, rangeOf(*where), "write '" + name + " = ...': a name's type comes "
                                                                         "from its value (a float or an rgb/vec3)");
        return 0;
      }
  }
  bool atEnd = found == YYSYMBOL_YYEOF || found == YYSYMBOL_END_OF_INPUT_LINE;
  if (atEnd && !ctx.openBrackets.empty()) {
    message = "the file ends inside a bracket that is never closed";
  } else if (wantsExpression) {
    message += ", expected an expression";
  } else if (count > 0 && count <= 4) {
    message += ", expected ";
    for (int i = 0; i < count; ++i)
      message += std::string(i ? (i + 1 == count ? " or " : ", ") : "") + yysymbol_name(expected[i]);
  }
  brdf::Diagnostic &d = ctx.diags.error(rangeOf(*where), message);
  if (wantsClose && !ctx.openBrackets.empty())
    brdf::DiagnosticEngine::addNote(d, ctx.openBrackets.back(), "to match this bracket, which is never closed");
  return 0;
}
