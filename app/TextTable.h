#pragma once
// A plain aligned text table for terminal output.
#include <string>
#include <vector>

namespace sccmix::app {

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void addRow(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  /// Columns after the first are right-aligned (numbers).
  std::string str() const;
  /// Markdown (pipe table) form.
  std::string markdown() const;
  /// CSV form (RFC 4180 quoting).
  std::string csv() const;
  const std::vector<std::string>& header() const { return header_; }
  const std::vector<std::vector<std::string>>& rows() const { return rows_; }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

/// Fixed-point formatting with `digits` decimals; scientific notation from 1e9 on.
std::string fixed(double v, int digits);

}  // namespace sccmix::app
