#pragma once
/// Result rows as CSV (a header, then one line a row; RFC 4180 quoting) or JSON Lines (one
/// object a row), every column of the store's `results` table.

#include <string>
#include <vector>

#include "eval/store/result.h"

namespace seekbench::eval {

std::string RowsCsv(const std::vector<ResultRow>& rows);
std::string RowsJsonl(const std::vector<ResultRow>& rows);

}  // namespace seekbench::eval
