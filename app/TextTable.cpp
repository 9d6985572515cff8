#include "TextTable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sccmix::app {

std::string fixed(double v, int digits) {
  // Past kMaxFixed the digits before the point say nothing a reader can use (and would
  // be cut): scientific notation, with as many decimals as asked, at least 3.
  constexpr double kMaxFixed = 1e9;
  char buf[64];
  if (std::isfinite(v) && std::abs(v) >= kMaxFixed)
    std::snprintf(buf, sizeof buf, "%.*e", std::max(digits, 3), v);
  else
    std::snprintf(buf, sizeof buf, "%.*f", std::min(digits, 17), v);
  return buf;
}

std::string TextTable::str() const {
  std::vector<size_t> w(header_.size(), 0);
  auto widen = [&](const std::vector<std::string>& r) {
    for (size_t i = 0; i < r.size() && i < w.size(); ++i) w[i] = std::max(w[i], r[i].size());
  };
  widen(header_);
  for (const auto& r : rows_) widen(r);
  std::ostringstream out;
  auto line = [&](const std::vector<std::string>& r) {
    for (size_t i = 0; i < w.size(); ++i) {
      const std::string cell = i < r.size() ? r[i] : "";
      const std::string pad(w[i] - cell.size(), ' ');
      out << (i ? "  " : "") << (i ? pad + cell : cell + pad);
    }
    out << "\n";
  };
  line(header_);
  size_t total = 0;
  for (size_t i = 0; i < w.size(); ++i) total += w[i] + (i ? 2 : 0);
  out << std::string(total, '-') << "\n";
  for (const auto& r : rows_) line(r);
  return out.str();
}

std::string TextTable::markdown() const {
  std::ostringstream out;
  auto line = [&](const std::vector<std::string>& r) {
    out << "|";
    for (size_t i = 0; i < header_.size(); ++i) out << " " << (i < r.size() ? r[i] : "") << " |";
    out << "\n";
  };
  line(header_);
  out << "|";
  for (size_t i = 0; i < header_.size(); ++i) out << (i ? " ---: |" : " --- |");
  out << "\n";
  for (const auto& r : rows_) line(r);
  return out.str();
}

std::string TextTable::csv() const {
  std::ostringstream out;
  auto cell = [](const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  auto line = [&](const std::vector<std::string>& r) {
    for (size_t i = 0; i < r.size(); ++i) out << (i ? "," : "") << cell(r[i]);
    out << "\n";
  };
  line(header_);
  for (const auto& r : rows_) line(r);
  return out.str();
}

}  // namespace sccmix::app
