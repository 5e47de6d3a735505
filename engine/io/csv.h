// Comma-separated values as RFC 4180 has them: a field holding a comma, a quote or a line
// break is quoted, quotes doubled. Device names contain commas ("llvmpipe (LLVM 15, 256
// bits)"), so every CSV celvk writes goes through here; the parser is what tests read with.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace celvk {

std::string csvField(std::string_view text);

// The fields joined by commas, ending in "\n".
std::string csvRow(const std::vector<std::string>& fields);

// Rows of fields; throws celvk::Error on an unterminated quote. A final line break is
// optional; empty lines are kept as rows with one empty field.
std::vector<std::vector<std::string>> parseCsv(std::string_view text);

// A number as CSV and tables show it: fixed, `decimals` after the point.
std::string formatNumber(double value, int decimals = 4);

}  // namespace celvk
