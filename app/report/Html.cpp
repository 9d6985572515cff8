#include "report/Html.h"

#include "report/Svg.h"

namespace sccmix::app::report {

namespace {

constexpr const char* kStyle = R"(
@page { size: A4; margin: 14mm; }
body { font-family: sans-serif; font-size: 10.5pt; color: #222222; max-width: 186mm;
       margin: 0 auto; padding: 8px; background: #ffffff; }
h1 { font-size: 17pt; margin: 0.2em 0 0.4em 0; }
h2 { font-size: 13.5pt; margin: 1.2em 0 0.4em 0; border-bottom: 1px solid #999999; }
h3 { font-size: 11.5pt; margin: 1em 0 0.3em 0; }
table { border-collapse: collapse; margin: 0.4em 0 0.8em 0; font-size: 9pt; }
th, td { border: 1px solid #bbbbbb; padding: 2px 6px; }
th { background: #eeeeee; text-align: left; }
td.n { text-align: right; font-variant-numeric: tabular-nums; }
caption { caption-side: bottom; font-size: 8.5pt; color: #555555; text-align: left; padding-top: 3px; }
figure { margin: 0.6em 0 1em 0; break-inside: avoid; page-break-inside: avoid; }
figcaption { font-size: 8.5pt; color: #444444; margin-top: 2px; }
svg.chart { max-width: 100%; height: auto; display: block; }
p.note { font-size: 8.5pt; color: #555555; }
div.page-break { break-before: page; page-break-before: always; }
footer { margin-top: 2em; font-size: 8pt; color: #666666; border-top: 1px solid #cccccc; }
@media print { body { padding: 0; } h2, h3 { break-after: avoid; page-break-after: avoid; } }
)";

// Marks on <html> how many charts the browser laid out with a size, and script errors.
constexpr const char* kScript = R"(//<![CDATA[
(function () {
  var errors = 0;
  var root = document.documentElement;
  window.addEventListener('error', function () { errors++; root.setAttribute('data-errors', String(errors)); });
  document.addEventListener('DOMContentLoaded', function () {
    var charts = document.querySelectorAll('svg.chart');
    var rendered = 0;
    for (var i = 0; i < charts.length; i++) {
      var box = charts[i].getBoundingClientRect();
      if (box.width > 0 && box.height > 0 && charts[i].querySelectorAll('*').length > 3) rendered++;
    }
    root.setAttribute('data-charts', String(charts.length));
    root.setAttribute('data-charts-rendered', String(rendered));
    root.setAttribute('data-errors', String(errors));
  });
})();
//]]>)";

}  // namespace

void HtmlDocument::heading(int level, const std::string& text) {
  const std::string h = "h" + std::to_string(level);
  body_ += "<" + h + ">" + esc(text) + "</" + h + ">\n";
}

void HtmlDocument::paragraph(const std::string& text) {
  body_ += "<p>" + esc(text) + "</p>\n";
}

void HtmlDocument::note(const std::string& text) {
  body_ += "<p class=\"note\">" + esc(text) + "</p>\n";
}

void HtmlDocument::table(const std::vector<std::string>& header,
                         const std::vector<std::vector<std::string>>& rows,
                         const std::string& caption, bool numeric) {
  std::string t = "<table>";
  if (!caption.empty()) t += "<caption>" + esc(caption) + "</caption>";
  t += "<thead><tr>";
  for (const auto& h : header) t += "<th>" + esc(h) + "</th>";
  t += "</tr></thead><tbody>";
  for (const auto& r : rows) {
    t += "<tr>";
    for (size_t i = 0; i < r.size(); ++i)
      t += (numeric && i > 0 ? "<td class=\"n\">" : "<td>") + esc(r[i]) + "</td>";
    t += "</tr>";
  }
  body_ += t + "</tbody></table>\n";
}

void HtmlDocument::figure(const std::string& svg, const std::string& caption) {
  ++figures_;
  body_ += "<figure>" + svg + "<figcaption>Figure " + std::to_string(figures_) + ". " +
           esc(caption) + "</figcaption></figure>\n";
}

void HtmlDocument::pageBreak() {
  body_ += "<div class=\"page-break\"></div>\n";
}

std::string HtmlDocument::str(const std::string& footer) const {
  return "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n"
         "<meta charset=\"utf-8\"/>\n<title>" +
         esc(title_) + "</title>\n<style>" + kStyle + "</style>\n<script>" + kScript +
         "</script>\n</head>\n<body>\n<h1>" + esc(title_) + "</h1>\n" + body_ + "<footer>" +
         esc(footer) + "</footer>\n</body>\n</html>\n";
}

}  // namespace sccmix::app::report
