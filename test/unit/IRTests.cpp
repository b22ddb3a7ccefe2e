// The IR library: builder, printer, textual parser and verifier.
#include "TestHelpers.h"
#include "brdf/IRBuilder.h"
#include "brdf/Interpreter.h"
#include "brdf/IRParser.h"
#include "brdf/IRPrinter.h"
#include "brdf/IRVerifier.h"
#include "brdf/PassManager.h"
#include <catch2/catch.hpp>
#include <cmath>

using namespace brdf;
using namespace brdf::test;

static std::unique_ptr<Function> parseText(const std::string &text, std::string *messages = nullptr) {
  SourceBuffer source("t.bir", text);
  DiagnosticEngine diags(&source);
  auto f = parseIR(source, diags);
  if (messages)
    *messages = diags.str();
  return f;
}

TEST_CASE("builder: broadcasting inserts splats and shares leaves", "[ir][builder]") {
  Function f;
  f.params.push_back(Parameter{"kd", ParamKind::Color, {1, 1, 1}, std::nullopt, false, "", {}});
  IRBuilder b(f);
  Instruction *kd = b.param(0);
  CHECK(b.param(0) == kd);
  CHECK(b.input(Builtin::N) == b.input(Builtin::N));
  Instruction *two = b.constFloat(2);
  Instruction *product = b.elementwise(Opcode::Mul, {kd, two});
  CHECK(product->type == Type::Vec3);
  CHECK(product->operand(1)->op == Opcode::Splat);
  Instruction *cmp = b.elementwise(Opcode::Lt, {two, two});
  CHECK(cmp->type == Type::Float);
  Instruction *sel = b.select(cmp, kd, two);
  CHECK(sel->type == Type::Vec3);
  CHECK(sel->operand(2)->op == Opcode::Splat);
  f.result = sel;
  CHECK(verifyFunction(f).empty());
}

TEST_CASE("verifier: finds broken invariants", "[ir][verifier]") {
  Function f;
  IRBuilder b(f);
  Instruction *n = b.input(Builtin::N);
  Instruction *x = b.constFloat(1);
  b.create(Opcode::Add, Type::Float, {n, x}); // vec3 + float without a splat
  b.create(Opcode::Dot, Type::Vec3, {n, n});  // dot gives a float
  f.result = nullptr;
  auto problems = verifyFunction(f);
  REQUIRE(problems.size() >= 3);
  CHECK(problems[0].message.find("operand 0 must be a float") != std::string::npos);
  CHECK(problems[1].message.find("result must be a float") != std::string::npos);
  CHECK(problems.back().message.find("no result") != std::string::npos);

  Function g;
  IRBuilder gb(g);
  Instruction *later = gb.constFloat(2);
  Instruction *use = gb.create(Opcode::Neg, Type::Float, {later});
  std::swap(g.body[0], g.body[1]); // the use now comes first
  g.result = use;
  auto order = verifyFunction(g);
  REQUIRE(!order.empty());
  CHECK(order[0].message.find("used before it is defined") != std::string::npos);

  // An extract of component 3, built in memory (the .bir parser refuses it
  // first, so only the verifier guards IR built through the API; a mutant
  // that let 3 pass survived the suite).
  for (unsigned component : {2u, 3u}) {
    Function h;
    IRBuilder hb(h);
    Instruction *e = hb.create(Opcode::Extract, Type::Float, {hb.input(Builtin::N)}, component);
    h.result = hb.create(Opcode::Splat, Type::Vec3, {e});
    h.tangentFrame = true;
    auto found = verifyFunction(h);
    INFO("component " << component);
    CHECK(found.empty() == (component == 2));
    if (!found.empty())
      CHECK(found[0].message.find("the component must be 0, 1 or 2") != std::string::npos);
  }
}

TEST_CASE("printer and parser: print(parse(print(ir))) == print(ir) for every example", "[ir][roundtrip]") {
  for (const std::string &path : exampleFiles()) {
    for (unsigned level : {0u, 2u}) {
      INFO(path << " -O" << level);
      Compiled c = compile(readFile(path), path);
      REQUIRE(c.function);
      PassManager pm;
      pm.addOptimizationLevel(level);
      REQUIRE(pm.run(*c.function).empty());
      std::string once = printFunction(*c.function);
      std::string messages;
      auto reparsed = parseText(once, &messages);
      INFO(messages);
      REQUIRE(reparsed);
      CHECK(verifyFunction(*reparsed).empty());
      CHECK(printFunction(*reparsed) == once);
      // And the reparsed IR computes the same values.
      Vec3d wi = unitVector(35, 10), wo = unitVector(50, 200);
      CHECK(evaluateAt(*reparsed, wi, wo) == evaluateAt(*c.function, wi, wo));
    }
  }
}

TEST_CASE("IR parser: special numbers, names and locations survive", "[ir][parser]") {
  std::string text = "brdf \"odd \\\"name\\\"\" cosine {\n"
                     "  param @k: float = -0.5 in [-1, 1] implicit  !3:4\n"
                     "  %a = const float inf\n"
                     "  %b = const float -inf\n"
                     "  %0 = const vec3 (1e-300, 0.1, nan)\n"
                     "  %x.1 = extract float %0, 2  !7:9\n"
                     "  %2 = param float @k\n"
                     "  %3 = select float %2, %a, %b\n"
                     "  ret %3\n}\n";
  std::string messages;
  auto f = parseText(text, &messages);
  INFO(messages);
  REQUIRE(f);
  CHECK(f->name == "odd \"name\"");
  CHECK(f->cosineIncluded);
  CHECK(f->params[0].implicit);
  CHECK(std::isinf(f->body[0]->constant[0]));
  CHECK(std::isnan(f->body[2]->constant[2]));
  CHECK(f->body[3]->loc == SourceLocation{7, 9});
  CHECK(printFunction(*parseText(printFunction(*f))) == printFunction(*f));
}

TEST_CASE("IR parser: errors name the line and column", "[ir][parser][diagnostics]") {
  struct Case {
    const char *text, *message;
  };
  const Case cases[] = {
      {"", "t.bir:1:1: error: expected 'brdf'"},
      {"brdf \"x\" {\n  %0 = foo float %1\n  ret %0\n}\n", "t.bir:2:8: error: unknown opcode 'foo'"},
      {"brdf \"x\" {\n  %0 = neg float %1\n  ret %0\n}\n", "t.bir:2:18: error: use of undefined value '%1'"},
      {"brdf \"x\" {\n  %0 = const half 1\n  ret %0\n}\n", "t.bir:2:14: error: unknown type 'half'"},
      {"brdf \"x\" {\n  %0 = const float 1\n}\n", "the function has no 'ret'"},
      {"brdf \"x\" {\n  %0 = const float 1\n  %0 = const float 2\n  ret %0\n}\n", "t.bir:3:3: error: value '%0' is defined twice"},
      {"brdf \"x\" {\n  %0 = param float @k\n  ret %0\n}\n", "unknown parameter '@k'"},
      {"brdf \"x\" {\n  %0 = const float 1x\n  ret %0\n}\n", "t.bir:2:20: error: malformed number"},
      {"brdf \"x\" {\n  %0 = input vec3 Q\n  ret %0\n}\n", "expected a builtin vector"},
      {"brdf \"x\" {\n  %0 = const float 1\n  ret %0\n", "expected '}'"},
  };
  for (const Case &k : cases) {
    INFO(k.text);
    std::string messages;
    CHECK(!parseText(k.text, &messages));
    INFO(messages);
    CHECK(messages.find(k.message) != std::string::npos);
  }
}

TEST_CASE("ir: every pass gives the same text on the printed IR as in memory", "[ir]") {
  // The textual IR is the whole IR: a field a pass leaves behind that the
  // printer does not show (constfold's immediate, once) would make the two
  // differ, and the verifier rejects it.
  for (const std::string &path : brdf::test::exampleFiles()) {
    for (unsigned level : {0u, 1u}) {
      brdf::test::Compiled c = brdf::test::compile(brdf::test::readFile(path), path);
      REQUIRE(c.function);
      brdf::PassManager start;
      start.addOptimizationLevel(level);
      REQUIRE(start.run(*c.function).empty());
      for (const brdf::PassInfo &pass : brdf::registeredPasses()) {
        INFO(path << " -O" << level << " then " << pass.name);
        std::string text = brdf::printFunction(*c.function);
        brdf::SourceBuffer buffer("x.bir", text);
        brdf::DiagnosticEngine diags(&buffer);
        std::unique_ptr<brdf::Function> parsed = brdf::parseIR(buffer, diags);
        REQUIRE(parsed);
        // The in-memory IR goes through every pass in turn, so whatever a
        // pass leaves hidden reaches the next one.
        brdf::PassOptions options;
        options.maxRelativeError = 1e-3;
        for (brdf::Function *f : {c.function.get(), parsed.get()}) {
          auto p = pass.create(options);
          p->run(*f);
          CHECK(brdf::verifyFunction(*f).empty());
        }
        CHECK(brdf::printFunction(*c.function) == brdf::printFunction(*parsed));
      }
    }
  }
}

TEST_CASE("ir: constfold, cse and dce leave one copy of each constant", "[ir]") {
  brdf::test::Compiled c = brdf::test::compile("a = rgb(2, 1, 3)[1]\nx = dot(N, I)\nx * a + x * 1");
  REQUIRE(c.function);
  brdf::PassManager pm;
  REQUIRE(pm.addPipeline("constfold,cse,dce").ok());
  REQUIRE(pm.run(*c.function).empty());
  std::string text = brdf::printFunction(*c.function);
  INFO(text);
  size_t first = text.find("const float 1");
  REQUIRE(first != std::string::npos);
  CHECK(text.find("const float 1", first + 1) == std::string::npos);
}

TEST_CASE("opcodes: every row of Opcodes.def is consistent and has a meaning", "[ir][opcodes]") {
  Function f;
  for (unsigned i = 0; i < kOpcodeCount; ++i) {
    Opcode op = Opcode(i);
    INFO(opcodeName(op));
    // The textual IR spells each opcode once, and reads it back.
    CHECK(parseOpcodeName(opcodeName(op)) == op);
    CHECK(opcodeOperandCount(op) <= 3);
    CHECK((opcodeKind(op) == OpcodeKind::Leaf) == (opcodeOperandCount(op) == 0));
    if (isCommutative(op))
      CHECK(opcodeOperandCount(op) == 2);
    if (hasIndexImmediate(op))
      CHECK(opcodeOperandCount(op) == 1);
    // Every lane-by-lane opcode means something at ordinary operands: one
    // added to the table without a case in the interpreter evaluates to NaN.
    bool approximation = op == Opcode::ApproxExp2 || op == Opcode::ApproxLog2;
    if ((opcodeKind(op) == OpcodeKind::Elementwise || opcodeKind(op) == OpcodeKind::Logic) && !approximation) {
      Instruction *inst = f.create(op, Type::Float, {}, {});
      inst->numOperands = opcodeOperandCount(op);
      Vec3d operands[3] = {{0.25, 0.25, 0.25}, {0.5, 0.5, 0.5}, {0.75, 0.75, 0.75}};
      CHECK(std::isfinite(evaluateInstruction<double>(*inst, operands)[0]));
    }
  }
  CHECK(parseOpcodeName("no-such-opcode") == std::nullopt);
}
