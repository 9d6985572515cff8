#pragma once
// One self-contained HTML report (ReportCommand.h): XHTML-compatible markup
// (every element closed, so that an XML parser reads it), inline CSS laid out
// for A4 (figures are not split across pages), inline SVG charts (Svg.h), and
// a small inline script that, in a browser, marks on <html> how many charts
// were laid out with a size (data-charts, data-charts-rendered) and how many
// script errors occurred (data-errors), for the browser test. No network, no
// external files.
#include <string>
#include <vector>

namespace sccmix::app::report {

class HtmlDocument {
 public:
  explicit HtmlDocument(std::string title) : title_(std::move(title)) {}

  void heading(int level, const std::string& text);
  void paragraph(const std::string& text);
  /// A paragraph in small grey type (provenance, notes).
  void note(const std::string& text);
  /// A table; cells are text (escaped). numeric: columns after the first right-aligned.
  void table(const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows, const std::string& caption = "",
             bool numeric = true);
  /// A figure: an SVG chart (Svg.h) and its caption.
  void figure(const std::string& svg, const std::string& caption);
  /// Starts a new page when printed.
  void pageBreak();

  int figures() const { return figures_; }
  /// The whole document; `footer` closes it (the command and version).
  std::string str(const std::string& footer) const;

 private:
  std::string title_;
  std::string body_;
  int figures_ = 0;
};

}  // namespace sccmix::app::report
