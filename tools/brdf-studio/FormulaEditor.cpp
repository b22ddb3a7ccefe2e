#include "FormulaEditor.h"
#include "brdf/Frontend.h"
#include <QHelpEvent>
#include <QPainter>
#include <QRegularExpression>
#include <QTextBlock>
#include <QToolTip>

namespace brdf::studio {
namespace {

class LineNumberArea : public QWidget {
public:
  explicit LineNumberArea(FormulaEditor *editor) : QWidget(editor), editor_(editor) {}
  QSize sizeHint() const override { return {editor_->lineNumberAreaWidth(), 0}; }

protected:
  void paintEvent(QPaintEvent *event) override { editor_->paintLineNumbers(event); }

private:
  FormulaEditor *editor_;
};

QTextCharFormat colored(const char *color, bool bold = false, bool italic = false) {
  QTextCharFormat f;
  f.setForeground(QColor(color));
  if (bold)
    f.setFontWeight(QFont::Bold);
  f.setFontItalic(italic);
  return f;
}

} // namespace

FormulaHighlighter::FormulaHighlighter(QTextDocument *document) : QSyntaxHighlighter(document) {
  for (const std::string &name : builtinFunctionNames())
    builtins_.insert(QString::fromStdString(name));
}

void FormulaHighlighter::setParameterNames(const std::vector<std::string> &names) {
  std::set<QString> next;
  for (const std::string &n : names)
    next.insert(QString::fromStdString(n));
  if (next != parameters_) {
    parameters_ = std::move(next);
    rehighlight();
  }
}

void FormulaHighlighter::highlightBlock(const QString &text) {
  static const QRegularExpression token(
      R"((#.*|//.*)|(@[A-Za-z_]\w*)|("[^"]*"?)|(\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?)|([A-Za-z_]\w*))");
  static const std::set<QString> keywords = {"param", "color", "bool", "true", "false", "in", "pi", "float"};
  static const std::set<QString> vectors = {"I", "O", "N", "H", "R", "T", "B", "L", "V"};
  const QTextCharFormat comment = colored("#6a737d", false, true), directive = colored("#b31d28", true),
                        keyword = colored("#005cc5", true), builtin = colored("#6f42c1"),
                        number = colored("#e36209"), parameter = colored("#22863a", true),
                        vector = colored("#d73a49"), string = colored("#032f62");
  for (auto it = token.globalMatch(text); it.hasNext();) {
    QRegularExpressionMatch m = it.next();
    int start = int(m.capturedStart()), length = int(m.capturedLength());
    if (m.capturedLength(1))
      setFormat(start, length, comment);
    else if (m.capturedLength(2))
      setFormat(start, length, directive);
    else if (m.capturedLength(3))
      setFormat(start, length, string);
    else if (m.capturedLength(4))
      setFormat(start, length, number);
    else {
      QString word = m.captured(5);
      if (keywords.count(word))
        setFormat(start, length, keyword);
      else if (parameters_.count(word))
        setFormat(start, length, parameter);
      else if (builtins_.count(word))
        setFormat(start, length, builtin);
      else if (vectors.count(word))
        setFormat(start, length, vector);
    }
  }
}

FormulaEditor::FormulaEditor(QWidget *parent)
    : QPlainTextEdit(parent), lineNumbers_(new LineNumberArea(this)), highlighter_(new FormulaHighlighter(document())) {
  QFont mono("Monospace");
  mono.setStyleHint(QFont::TypeWriter);
  setFont(mono);
  setLineWrapMode(QPlainTextEdit::NoWrap);
  connect(this, &QPlainTextEdit::blockCountChanged, this, [this] { setViewportMargins(lineNumberAreaWidth(), 0, 0, 0); });
  connect(this, &QPlainTextEdit::updateRequest, this, [this](const QRect &rect, int dy) {
    if (dy)
      lineNumbers_->scroll(0, dy);
    else
      lineNumbers_->update(0, rect.y(), lineNumbers_->width(), rect.height());
  });
  setViewportMargins(lineNumberAreaWidth(), 0, 0, 0);
}

int FormulaEditor::lineNumberAreaWidth() const {
  int digits = QString::number(std::max(1, blockCount())).size();
  return 12 + fontMetrics().horizontalAdvance(QLatin1Char('9')) * std::max(2, digits);
}

void FormulaEditor::resizeEvent(QResizeEvent *event) {
  QPlainTextEdit::resizeEvent(event);
  QRect r = contentsRect();
  lineNumbers_->setGeometry(QRect(r.left(), r.top(), lineNumberAreaWidth(), r.height()));
}

void FormulaEditor::paintLineNumbers(QPaintEvent *event) {
  QPainter painter(lineNumbers_);
  painter.fillRect(event->rect(), QColor("#f3f3f3"));
  std::set<unsigned> errorLines;
  for (const Diagnostic &d : diagnostics_)
    if (d.severity == Severity::Error)
      errorLines.insert(d.range.begin.line);
  QTextBlock block = firstVisibleBlock();
  int top = int(blockBoundingGeometry(block).translated(contentOffset()).top());
  while (block.isValid() && top <= event->rect().bottom()) {
    int bottom = top + int(blockBoundingRect(block).height());
    unsigned line = unsigned(block.blockNumber() + 1);
    if (block.isVisible() && bottom >= event->rect().top()) {
      painter.setPen(errorLines.count(line) ? QColor("#cb2431") : QColor("#959da5"));
      painter.drawText(0, top, lineNumbers_->width() - 6, fontMetrics().height(), Qt::AlignRight,
                       QString::number(line));
    }
    block = block.next();
    top = bottom;
  }
}

QTextCursor FormulaEditor::cursorAt(unsigned line, unsigned byteColumn) const {
  QTextBlock block = document()->findBlockByNumber(int(line) - 1);
  QTextCursor cursor(document());
  if (!block.isValid()) {
    cursor.movePosition(QTextCursor::End);
    return cursor;
  }
  // Diagnostic columns count UTF-8 bytes; the document counts UTF-16 units.
  QByteArray bytes = block.text().toUtf8();
  int units = int(QString::fromUtf8(bytes.left(int(byteColumn) - 1)).size());
  cursor.setPosition(block.position() + std::min(units, int(block.length()) - 1));
  return cursor;
}

void FormulaEditor::goTo(unsigned line, unsigned byteColumn) {
  setTextCursor(cursorAt(line, byteColumn));
  setFocus();
}

void FormulaEditor::setDiagnostics(const std::vector<Diagnostic> &diagnostics) {
  diagnostics_ = diagnostics;
  refreshSelections();
  lineNumbers_->update();
}

void FormulaEditor::setFlaggedLines(const std::set<unsigned> &lines) {
  flagged_ = lines;
  refreshSelections();
}

void FormulaEditor::refreshSelections() {
  QList<QTextEdit::ExtraSelection> selections;
  for (unsigned line : flagged_) {
    QTextEdit::ExtraSelection s;
    s.format.setBackground(QColor("#fff5b1"));
    s.format.setProperty(QTextFormat::FullWidthSelection, true);
    s.cursor = cursorAt(line, 1);
    selections.append(s);
  }
  for (const Diagnostic &d : diagnostics_) {
    if (!d.range.begin.valid())
      continue;
    QTextEdit::ExtraSelection s;
    s.format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
    s.format.setUnderlineColor(d.severity == Severity::Error ? QColor("#cb2431") : QColor("#dbab09"));
    s.cursor = cursorAt(d.range.begin.line, d.range.begin.column);
    QTextCursor end = d.range.end.valid() ? cursorAt(d.range.end.line, d.range.end.column) : s.cursor;
    if (end.position() <= s.cursor.position()) // an empty range still shows one character
      end.setPosition(s.cursor.position() + 1 < document()->characterCount() ? s.cursor.position() + 1
                                                                             : s.cursor.position());
    s.cursor.setPosition(end.position(), QTextCursor::KeepAnchor);
    selections.append(s);
  }
  setExtraSelections(selections);
}

void FormulaEditor::applyFixIt(const FixIt &fix) {
  QTextCursor cursor = cursorAt(fix.range.begin.line, fix.range.begin.column);
  QTextCursor end = fix.range.end.valid() ? cursorAt(fix.range.end.line, fix.range.end.column) : cursor;
  cursor.beginEditBlock();
  cursor.setPosition(end.position(), QTextCursor::KeepAnchor);
  cursor.insertText(QString::fromStdString(fix.replacement));
  cursor.endEditBlock();
}

bool FormulaEditor::event(QEvent *event) {
  if (event->type() != QEvent::ToolTip)
    return QPlainTextEdit::event(event);
  auto *help = static_cast<QHelpEvent *>(event);
  QPoint inViewport = viewport()->mapFromGlobal(help->globalPos());
  int position = cursorForPosition(inViewport).position();
  QString text;
  for (const Diagnostic &d : diagnostics_) {
    if (!d.range.begin.valid())
      continue;
    int begin = cursorAt(d.range.begin.line, d.range.begin.column).position();
    int end = d.range.end.valid() ? cursorAt(d.range.end.line, d.range.end.column).position() : begin + 1;
    if (position < begin || position > std::max(end, begin + 1))
      continue;
    if (!text.isEmpty())
      text += "\n\n";
    text += QString::fromStdString((d.severity == Severity::Error ? "error: " : "warning: ") + d.message);
    for (const auto &note : d.notes)
      text += QString::fromStdString("\nnote: " + note.message);
  }
  if (text.isEmpty())
    QToolTip::hideText();
  else
    QToolTip::showText(help->globalPos(), text, this);
  return true;
}

} // namespace brdf::studio
