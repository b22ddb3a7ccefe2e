#include "brdf/IRParser.h"
#include "brdf/IRVerifier.h"
#include "brdf/Limits.h"
#include "brdf/Utf8.h"
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <unordered_map>

namespace brdf {

bool looksLikeIR(std::string_view text) {
  size_t i = 0;
  while (i < text.size()) {
    if (std::isspace((unsigned char)text[i])) {
      ++i;
    } else if (text[i] == ';') {
      while (i < text.size() && text[i] != '\n')
        ++i;
    } else {
      break;
    }
  }
  return text.substr(i, 5) == "brdf " || text.substr(i, 5) == "brdf\"";
}

namespace {

enum class Tok { End, Ident, Number, String, Local, Global, Punct, Bad };

struct Token {
  Tok kind = Tok::End;
  std::string text;
  SourceLocation loc;
  uint32_t length = 1;
};

class Lexer {
public:
  explicit Lexer(const std::string &text) : s_(text) {}

  Token next() {
    skipSpace();
    Token t;
    t.loc = {line_, col_};
    if (i_ >= s_.size())
      return t;
    char c = s_[i_];
    size_t start = i_;
    if (c == '%' || c == '@') {
      advance();
      // Names are the source's, Greek letters included (UTF-8 bytes).
      while (i_ < s_.size() && (std::isalnum((unsigned char)s_[i_]) || s_[i_] == '_' || s_[i_] == '.' ||
                                (unsigned char)s_[i_] >= 0x80))
        advance();
      t.kind = c == '%' ? Tok::Local : Tok::Global;
      t.text = s_.substr(start + 1, i_ - start - 1);
    } else if (c == '"') {
      advance();
      while (i_ < s_.size() && s_[i_] != '"' && s_[i_] != '\n') {
        if (s_[i_] == '\\' && i_ + 1 < s_.size())
          advance();
        t.text += s_[i_];
        advance();
      }
      if (i_ < s_.size() && s_[i_] == '"') {
        // Names go into JSON and generated code: they must be text.
        std::string_view raw = std::string_view(s_).substr(start + 1, i_ - start - 1);
        advance();
        t.kind = Tok::String;
        if (size_t bad = findInvalidUtf8(raw); bad != std::string_view::npos) {
          t.kind = Tok::Bad;
          t.loc.column += uint32_t(bad + 1); // a string is on one line
          t.text = invalidUtf8Message(raw, bad);
          t.length = 1;
          return t;
        }
      } else {
        t.kind = Tok::Bad;
        t.text = "unterminated string";
      }
    } else if (std::isdigit((unsigned char)c) || c == '-' || c == '+' || c == '.') {
      while (i_ < s_.size() && (std::isalnum((unsigned char)s_[i_]) || s_[i_] == '.' ||
                                ((s_[i_] == '-' || s_[i_] == '+') &&
                                 (i_ == start || s_[i_ - 1] == 'e' || s_[i_ - 1] == 'E'))))
        advance();
      t.kind = Tok::Number;
      t.text = s_.substr(start, i_ - start);
    } else if (std::isalpha((unsigned char)c) || c == '_') {
      while (i_ < s_.size() && (std::isalnum((unsigned char)s_[i_]) || s_[i_] == '_'))
        advance();
      t.kind = Tok::Ident;
      t.text = s_.substr(start, i_ - start);
    } else if (std::string_view("{}()[],=:!").find(c) != std::string_view::npos) {
      advance();
      t.kind = Tok::Punct;
      t.text = std::string(1, c);
    } else {
      advance();
      t.kind = Tok::Bad;
      t.text = "unexpected character";
    }
    t.length = uint32_t(std::max<size_t>(1, i_ - start));
    return t;
  }

private:
  void advance() {
    if (s_[i_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++i_;
  }
  void skipSpace() {
    while (i_ < s_.size()) {
      if (std::isspace((unsigned char)s_[i_])) {
        advance();
      } else if (s_[i_] == ';') {
        while (i_ < s_.size() && s_[i_] != '\n')
          advance();
      } else {
        break;
      }
    }
  }

  const std::string &s_;
  size_t i_ = 0;
  uint32_t line_ = 1, col_ = 1;
};

class Parser {
public:
  Parser(const SourceBuffer &source, DiagnosticEngine &diags, std::vector<SourceLocation> *positions)
      : lexer_(source.text()), diags_(diags), positions_(positions) {
    tok_ = lexer_.next();
  }

  std::unique_ptr<Function> parse() {
    auto f = std::make_unique<Function>();
    f_ = f.get();
    if (!parseHeader())
      return nullptr;
    while (!failed_ && !isPunct("}")) {
      if (tok_.kind == Tok::End) {
        error("expected '}' at the end of the function");
        break;
      }
      if (isIdent("param"))
        parseParam();
      else if (isIdent("ret"))
        parseRet();
      else if (isIdent("partial"))
        parsePartial();
      else if (tok_.kind == Tok::Local)
        parseInstruction();
      else
        error("expected 'param', an instruction '%name = ...' or 'ret'");
    }
    if (failed_)
      return nullptr;
    advance(); // '}'
    if (tok_.kind != Tok::End)
      return error("unexpected text after the function's closing '}'"), nullptr;
    if (!f_->result)
      return error("the function has no 'ret'"), nullptr;
    return f;
  }

private:
  void advance() { tok_ = lexer_.next(); }
  bool isPunct(const char *p) const { return tok_.kind == Tok::Punct && tok_.text == p; }
  bool isIdent(const char *p) const { return tok_.kind == Tok::Ident && tok_.text == p; }

  void error(const std::string &message) { errorAt(tok_, message); }

  // An error about `at`, a token already read (a number that was parsed
  // and then found wrong), not about the token after it.
  void errorAt(const Token &at, const std::string &message) {
    if (failed_)
      return;
    failed_ = true;
    std::string found = at.kind == Tok::End ? "end of file" : "'" + at.text + "'";
    if (at.kind == Tok::Bad)
      found = at.text;
    bool named = !at.text.empty() && message.find(at.text) != std::string::npos;
    diags_.error(SourceRange(at.loc, {at.loc.line, at.loc.column + at.length}),
                 named ? message : message + " (found " + found + ")");
  }

  bool expectPunct(const char *p) {
    if (!isPunct(p)) {
      error(std::string("expected '") + p + "'");
      return false;
    }
    advance();
    return true;
  }

  bool parseNumber(double &value) {
    bool special = tok_.kind == Tok::Ident && (tok_.text == "inf" || tok_.text == "nan");
    if (tok_.kind != Tok::Number && !special) {
      error("expected a number");
      return false;
    }
    char *end = nullptr;
    value = std::strtod(tok_.text.c_str(), &end);
    if (end != tok_.text.c_str() + tok_.text.size()) {
      error("malformed number");
      return false;
    }
    advance();
    return true;
  }

  bool parseTriple(std::array<double, 3> &v) {
    if (!expectPunct("("))
      return false;
    for (int k = 0; k < 3; ++k) {
      if (k && !expectPunct(","))
        return false;
      if (!parseNumber(v[k]))
        return false;
    }
    return expectPunct(")");
  }

  SourceLocation parseLocation() {
    SourceLocation loc;
    if (!isPunct("!"))
      return loc;
    Token start = tok_;
    advance();
    double line = 0, col = 0;
    if (tok_.kind != Tok::Number || !parseNumber(line) || !expectPunct(":") ||
        tok_.kind != Tok::Number || !parseNumber(col)) {
      error("expected a source location '!LINE:COLUMN'");
      return loc;
    }
    if (line < 1 || col < 1 || line > 1e9 || col > 1e9 || line != std::floor(line) || col != std::floor(col)) {
      errorAt(start, "a source location is two positive integers");
      return loc;
    }
    return {uint32_t(line), uint32_t(col)};
  }

  bool parseHeader() {
    if (!isIdent("brdf"))
      return error("expected 'brdf' at the start of textual IR"), false;
    advance();
    if (tok_.kind != Tok::String)
      return error("expected the BRDF's name as a string"), false;
    f_->name = tok_.text;
    advance();
    if (isIdent("source")) {
      advance();
      if (tok_.kind != Tok::String)
        return error("expected the source file's name as a string after 'source'"), false;
      f_->sourceFile = tok_.text;
      advance();
    }
    if (isIdent("cosine")) {
      f_->cosineIncluded = true;
      advance();
    }
    if (isIdent("tangents")) {
      f_->tangentFrame = true;
      advance();
    }
    return expectPunct("{");
  }

  void parseParam() {
    if (f_->params.size() == kMaxParameters)
      return error("this is parameter number " + std::to_string(kMaxParameters + 1) + "; the limit is " +
                   std::to_string(kMaxParameters) + " (docs/reliability.md)");
    advance();
    if (tok_.kind != Tok::Global)
      return error("expected a parameter name '@name'");
    Parameter p;
    p.name = tok_.text;
    if (p.name.empty() || f_->findParam(p.name) >= 0)
      return error(p.name.empty() ? "empty parameter name" : "parameter @" + p.name + " is declared twice");
    advance();
    if (!expectPunct(":"))
      return;
    if (isIdent("float"))
      p.kind = ParamKind::Float;
    else if (isIdent("color"))
      p.kind = ParamKind::Color;
    else if (isIdent("bool"))
      p.kind = ParamKind::Bool;
    else
      return error("expected a parameter kind: float, color or bool");
    advance();
    if (!expectPunct("="))
      return;
    Token defaultToken = tok_;
    if (p.kind == ParamKind::Color) {
      if (!parseTriple(p.defaultValue))
        return;
    } else {
      if (!parseNumber(p.defaultValue[0]))
        return;
      p.defaultValue[1] = p.defaultValue[2] = p.defaultValue[0];
    }
    Token rangeToken = tok_;
    if (isIdent("in")) {
      advance();
      double lo = 0, hi = 0;
      if (!expectPunct("[") || !parseNumber(lo) || !expectPunct(",") || !parseNumber(hi) || !expectPunct("]"))
        return;
      p.range = std::make_pair(lo, hi);
    }
    if (isIdent("implicit")) {
      p.implicit = true;
      advance();
    }
    if (isIdent("doc")) {
      advance();
      if (tok_.kind != Tok::String)
        return error("expected the parameter's documentation as a string after 'doc'");
      p.doc = tok_.text;
      advance();
    }
    if (ParameterProblem problem = checkParameterValues(p); !problem.message.empty())
      return errorAt(problem.aboutRange ? rangeToken : defaultToken, "parameter @" + p.name + ": " + problem.message);
    p.loc = parseLocation();
    f_->params.push_back(std::move(p));
  }

  Instruction *parseOperand() {
    if (tok_.kind != Tok::Local) {
      error("expected an operand '%name'");
      return nullptr;
    }
    auto it = values_.find(tok_.text);
    if (it == values_.end()) {
      error("use of undefined value '%" + tok_.text + "'");
      return nullptr;
    }
    advance();
    return it->second;
  }

  void parseInstruction() {
    if (f_->body.size() == kMaxInstructions)
      return error("'%" + tok_.text + "' is instruction number " + std::to_string(kMaxInstructions + 1) +
                   "; the limit is " + std::to_string(kMaxInstructions) + " (docs/reliability.md)");
    SourceLocation position = tok_.loc;
    std::string name = tok_.text;
    if (name.empty())
      return error("empty value name");
    if (values_.count(name))
      return error("value '%" + name + "' is defined twice");
    advance();
    if (!expectPunct("="))
      return;
    if (tok_.kind != Tok::Ident)
      return error("expected an opcode");
    auto op = parseOpcodeName(tok_.text);
    if (!op)
      return error("unknown opcode '" + tok_.text + "'");
    advance();
    if (tok_.kind != Tok::Ident)
      return error("expected a type, float or vec3");
    auto type = parseTypeName(tok_.text);
    if (!type)
      return error("unknown type '" + tok_.text + "' (the types are float and vec3)");
    advance();
    Instruction *inst = f_->create(*op, *type, {}, {});
    bool numeric = std::isdigit((unsigned char)name[0]);
    if (!numeric)
      inst->name = name;
    switch (*op) {
    case Opcode::Const:
      if (*type == Type::Float) {
        if (!parseNumber(inst->constant[0]))
          return;
        inst->constant[1] = inst->constant[2] = inst->constant[0];
      } else if (!parseTriple(inst->constant)) {
        return;
      }
      break;
    case Opcode::Param: {
      if (tok_.kind != Tok::Global)
        return error("expected a parameter '@name'");
      int index = f_->findParam(tok_.text);
      if (index < 0)
        return error("unknown parameter '@" + tok_.text + "'");
      inst->index = unsigned(index);
      advance();
      break;
    }
    case Opcode::Input: {
      auto b = tok_.kind == Tok::Ident ? parseBuiltinName(tok_.text) : std::nullopt;
      if (!b)
        return error("expected a builtin vector: I, O, N, H, R, T or B");
      inst->index = unsigned(*b);
      advance();
      break;
    }
#define BRDF_Elementwise_OPCODE(Enum, ...) case Opcode::Enum:
#define BRDF_Logic_OPCODE(Enum, ...) case Opcode::Enum:
#define BRDF_Special_OPCODE(Enum, ...) case Opcode::Enum:
#include "brdf/Opcodes.def"
      for (unsigned k = 0; k < opcodeOperandCount(*op); ++k) {
        if (k && !expectPunct(","))
          return;
        Instruction *operand = parseOperand();
        if (!operand)
          return;
        inst->operands[inst->numOperands++] = operand;
      }
      if (hasIndexImmediate(*op)) {
        double immediate = 0;
        if (!expectPunct(","))
          return;
        Token immediateToken = tok_;
        if (!parseNumber(immediate))
          return;
        if (*op == Opcode::Extract && immediate != 0 && immediate != 1 && immediate != 2)
          return errorAt(immediateToken, "the component of 'extract' is 0, 1 or 2");
        if (immediate < 0 || immediate > 64 || immediate != std::floor(immediate))
          return errorAt(immediateToken,
                         "the degree of '" + std::string(opcodeName(*op)) + "' is a small whole number");
        inst->index = unsigned(immediate);
      }
    }
    inst->loc = parseLocation();
    values_[name] = f_->append(inst);
    if (positions_)
      positions_->push_back(position);
  }

  void parseRet() {
    if (f_->result)
      return error("a function has exactly one 'ret'");
    advance();
    Instruction *value = parseOperand();
    if (!value)
      return;
    f_->result = value;
    f_->resultLoc = parseLocation();
  }

  // partial %value, @param[, component]: after the derivative transform.
  void parsePartial() {
    if (!f_->result)
      return error("'partial' comes after the function's 'ret'");
    advance();
    Partial d;
    d.value = parseOperand();
    if (!d.value || !expectPunct(","))
      return;
    if (tok_.kind != Tok::Global)
      return error("expected the parameter '@name' the partial is taken with respect to");
    int index = f_->findParam(tok_.text);
    if (index < 0)
      return error("unknown parameter @" + tok_.text);
    d.param = unsigned(index);
    advance();
    if (f_->params[d.param].kind == ParamKind::Color) {
      if (!expectPunct(","))
        return;
      double component = 0;
      Token at = tok_;
      if (!parseNumber(component))
        return;
      if (component != 0 && component != 1 && component != 2)
        return errorAt(at, "a colour's component is 0, 1 or 2");
      d.component = unsigned(component);
    } else if (isPunct(",")) {
      return error("@" + f_->params[d.param].name + " is a " +
                   (f_->params[d.param].kind == ParamKind::Bool ? "bool" : "float") + ": its partial has no component");
    }
    f_->partials.push_back(d);
  }

  Lexer lexer_;
  DiagnosticEngine &diags_;
  std::vector<SourceLocation> *positions_;
  Token tok_;
  Function *f_ = nullptr;
  std::unordered_map<std::string, Instruction *> values_;
  bool failed_ = false;
};

} // namespace

std::unique_ptr<Function> parseIR(const SourceBuffer &source, DiagnosticEngine &diags,
                                  std::vector<SourceLocation> *positions) {
  if (!checkSourceLimits(source, diags))
    return nullptr;
  return Parser(source, diags, positions).parse();
}

} // namespace brdf
