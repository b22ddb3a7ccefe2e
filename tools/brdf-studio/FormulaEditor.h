// The formula editor: line numbers, syntax highlighting (directives,
// keywords, builtins, parameters, numbers, comments) and the compiler's
// diagnostics inline: a squiggle under each range, the message and notes
// on hover, a highlighted line for brdf-check's findings.
#pragma once
#include "brdfc/Diagnostics.h"
#include <QPlainTextEdit>
#include <QSyntaxHighlighter>
#include <set>
#include <string>
#include <vector>

namespace brdf::studio {

// The studio shows what the public API returns.
using brdfc::Diagnostic;
using brdfc::FixIt;
using brdfc::Severity;

class FormulaHighlighter : public QSyntaxHighlighter {
public:
  explicit FormulaHighlighter(QTextDocument *document);
  // The parameters the last good build declared, highlighted as such.
  void setParameterNames(const std::vector<std::string> &names);

protected:
  void highlightBlock(const QString &text) override;

private:
  std::set<QString> builtins_, parameters_;
};

class FormulaEditor : public QPlainTextEdit {
  Q_OBJECT
public:
  explicit FormulaEditor(QWidget *parent = nullptr);
  void setDiagnostics(const std::vector<Diagnostic> &diagnostics);
  const std::vector<Diagnostic> &diagnostics() const { return diagnostics_; }
  // Lines brdf-check blames (1-based); empty clears.
  void setFlaggedLines(const std::set<unsigned> &lines);
  void setParameterNames(const std::vector<std::string> &names) { highlighter_->setParameterNames(names); }
  // Replaces a diagnostic's fix-it range with its text (one undo step).
  void applyFixIt(const FixIt &fix);
  // The cursor position of a 1-based line and byte column.
  QTextCursor cursorAt(unsigned line, unsigned byteColumn) const;
  void goTo(unsigned line, unsigned byteColumn);

  int lineNumberAreaWidth() const;
  void paintLineNumbers(QPaintEvent *event);

protected:
  void resizeEvent(QResizeEvent *event) override;
  bool event(QEvent *event) override; // tooltips

private:
  void refreshSelections();
  QWidget *lineNumbers_;
  FormulaHighlighter *highlighter_;
  std::vector<Diagnostic> diagnostics_;
  std::set<unsigned> flagged_;
};

} // namespace brdf::studio
