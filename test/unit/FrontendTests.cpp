// The lexer and parser through the frontend: every syntax form of
// language.md, and the diagnostics of the ones that are wrong.
#include "ParseContext.h"
#include "TestHelpers.h"
#include "brdf/IRPrinter.h"
#include <catch2/catch.hpp>

using namespace brdf;
using namespace brdf::test;

static ast::Program parse(const std::string &text, std::string *messages = nullptr) {
  SourceBuffer source("t.brdf", text);
  DiagnosticEngine diags(&source);
  ParseContext ctx(source, diags);
  parseSource(ctx);
  if (messages)
    *messages = diags.str();
  return std::move(ctx.program);
}

TEST_CASE("lexer: number forms of the paper and the extension", "[lexer]") {
  for (auto [text, value] : std::vector<std::pair<std::string, double>>{
           {"2", 2}, {"2.5", 2.5}, {"1.", 1}, {".5", 0.5}, {"1e-3", 1e-3}, {"2.5E+2", 250}, {"7e2", 700}}) {
    ast::Program p = parse(text);
    REQUIRE(p.stmts.size() == 1);
    const ast::Node &n = p.nodes[size_t(p.stmts[0].expr)];
    CHECK(n.kind == ast::NodeKind::Number);
    CHECK(n.number == value);
  }
}

TEST_CASE("lexer: comments, separators and line continuation", "[lexer]") {
  std::string messages;
  ast::Program p = parse("# a comment\nx = 1 // another\ny = max(x,\n  2); z = y\n\n", &messages);
  CHECK(messages.empty());
  REQUIRE(p.stmts.size() == 3);
  CHECK(p.stmts[0].name == "x");
  CHECK(p.stmts[1].name == "y");
  CHECK(p.stmts[2].name == "z");
  CHECK(p.stmts[2].range.begin.line == 4);
}

TEST_CASE("lexer: columns count bytes from 1", "[lexer]") {
  ast::Program p = parse("  abc = 1\n");
  REQUIRE(p.stmts.size() == 1);
  CHECK(p.stmts[0].nameRange.begin.line == 1);
  CHECK(p.stmts[0].nameRange.begin.column == 3);
  CHECK(p.stmts[0].nameRange.end.column == 6);
}

TEST_CASE("lexer: a bad character is reported once at its column", "[lexer]") {
  std::string messages;
  parse("x = 1\ny = x $ 2\n", &messages);
  CHECK(messages.find("t.brdf:2:7: error: unexpected character '$'") != std::string::npos);
  CHECK(messages.find("error", messages.find("error") + 1) == std::string::npos);
}

TEST_CASE("parser: precedence follows language.md", "[parser]") {
  // -x^2 is -(x^2); N.H^c is (N.H)^c; a ^ b ^ c is right associative.
  auto top = [](const std::string &text) {
    ast::Program p = parse(text);
    REQUIRE(p.stmts.size() == 1);
    return std::make_pair(p, p.stmts[0].expr);
  };
  {
    auto [p, e] = top("-x^2");
    CHECK(p.nodes[size_t(e)].kind == ast::NodeKind::Unary);
    CHECK(p.nodes[size_t(p.nodes[size_t(e)].children[0])].op == ast::Op::Pow);
  }
  {
    auto [p, e] = top("N.H^c");
    CHECK(p.nodes[size_t(e)].op == ast::Op::Pow);
    CHECK(p.nodes[size_t(p.nodes[size_t(e)].children[0])].op == ast::Op::DotProduct);
  }
  {
    auto [p, e] = top("a^b^c");
    const ast::Node &n = p.nodes[size_t(e)];
    CHECK(n.op == ast::Op::Pow);
    CHECK(p.nodes[size_t(n.children[1])].op == ast::Op::Pow);
  }
  {
    auto [p, e] = top("a < b && c || d ? 1 : 2");
    const ast::Node &n = p.nodes[size_t(e)];
    CHECK(n.kind == ast::NodeKind::Select);
    CHECK(p.nodes[size_t(n.children[0])].op == ast::Op::Or);
  }
  {
    auto [p, e] = top("1 + 2 * 3 - 4 / 5");
    CHECK(p.nodes[size_t(e)].op == ast::Op::Sub);
  }
}

TEST_CASE("parser: statements of every kind", "[parser]") {
  std::string messages;
  ast::Program p = parse("@name \"X\"\n@cosine\nparam kd: color = rgb(1, 0.5, 0)\nparam c = 32 in [1, 1000]\n"
                         "G(x, y) = x * y\nv = G(1, 2)\nv[0]\n",
                         &messages);
  CHECK(messages.empty());
  REQUIRE(p.stmts.size() == 7);
  CHECK(p.stmts[0].kind == ast::StmtKind::Directive);
  CHECK(p.stmts[0].text == "X");
  CHECK(p.stmts[1].kind == ast::StmtKind::Directive);
  CHECK(p.stmts[2].kind == ast::StmtKind::Param);
  CHECK(p.stmts[2].typeName == "color");
  CHECK(p.stmts[3].rangeMin >= 0);
  CHECK(p.stmts[4].kind == ast::StmtKind::FunctionDef);
  CHECK(p.stmts[4].functionParams == std::vector<std::string>{"x", "y"});
  CHECK(p.stmts[5].kind == ast::StmtKind::Assign);
  CHECK(p.stmts[6].kind == ast::StmtKind::Expression);
}

TEST_CASE("parser: recovers at statement boundaries and reports every error", "[parser]") {
  std::string messages;
  parse("a = 1 +\nb = (2\nc = 3 3\nd = 4\n", &messages);
  CHECK(messages.find("t.brdf:1:8: error") != std::string::npos);
  CHECK(messages.find("t.brdf:3:7: error") == std::string::npos); // swallowed by the open '('
  CHECK(messages.find("never closed") != std::string::npos);
  std::string more;
  parse("a = 1 +\nb = 2 2\nc = )\n", &more);
  CHECK(more.find("t.brdf:1:8: error") != std::string::npos);
  CHECK(more.find("t.brdf:2:7: error") != std::string::npos);
  CHECK(more.find("t.brdf:3:5: error") != std::string::npos);
}

TEST_CASE("parser: 100 000 nested parentheses parse without recursion", "[parser][limits]") {
  std::string text = "x = " + std::string(100000, '(') + "1" + std::string(100000, ')') + "\n";
  Compiled c = compile(text);
  REQUIRE(c.function);
  CHECK(evaluateAt(*c.function, {0, 0, 1}, {0, 0, 1})[0] == 1);
}
