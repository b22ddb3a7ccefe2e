// State shared by the Flex scanner and the Bison parser for one source.
#pragma once
#include "AST.h"
#include "brdf/Diagnostic.h"
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace brdf {

struct ParseContext {
  ParseContext(const SourceBuffer &source, DiagnosticEngine &diags) : source(source), diags(diags) {}

  const SourceBuffer &source;
  DiagnosticEngine &diags;
  ast::Program program;
  std::vector<std::vector<int>> lists; // argument lists under construction
  std::vector<std::string> strings;    // identifier and string token texts

  // Scanner state: open brackets (newlines inside them do not end a
  // statement) and the position of the next byte.
  std::vector<SourceLocation> openBrackets;
  uint32_t line = 1, column = 1;
  bool sentFinalNewline = false;
  int previousToken = 0;      // the last token returned, for the bars of |x|
  std::vector<int> openBars;  // |x| and ‖x‖ not yet closed: 1 for |, 2 for ‖
  double pendingExponent = 0; // after `x²` returned '^': the 2 to return next
  bool lexerReportedError = false; // the next syntax error repeats it: skip
  // Lines with a syntax error: Sema skips statements that start there, so a
  // half-parsed statement does not cascade into more errors.
  std::unordered_set<uint32_t> linesWithSyntaxErrors;

  // A `param` line's optional parts, reduced before the line itself.
  int pendingType = -1; // index into strings
  SourceRange pendingTypeRange;
  int pendingRangeMin = -1, pendingRangeMax = -1;
  std::vector<SourceRange> pendingWordRanges; // @allow's names, as they are read

  int addNode(ast::Node node) {
    program.nodes.push_back(std::move(node));
    return int(program.nodes.size()) - 1;
  }
  int addString(std::string s) {
    strings.push_back(std::move(s));
    return int(strings.size()) - 1;
  }
};

// "unexpected character '×' (U+00D7); write '*'": a UTF-8 character that
// is not part of the language, with its ASCII spelling where one exists.
std::string describeUnexpectedCharacter(std::string_view utf8);

// Parses the whole source into ctx.program; syntax errors go to ctx.diags.
void parseSource(ParseContext &ctx);

} // namespace brdf
