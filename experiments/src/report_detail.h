// Pieces of the HTML report (report.cpp): escaping and tables built from arbitrary JSON.
// Depends on nlohmann-json.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace glassbench::report_detail {

// Escapes & < > " ' for HTML text and attribute values.
std::string html_escape(std::string_view text);

// A JSON scalar as table cell text: numbers to 4 significant digits, null as an em dash.
std::string cell_text(const nlohmann::json& value);

// HTML tables for any JSON value: an object of objects of scalars is one table (a row per key,
// a column per inner key, deeper objects flattened with dots); deeper objects become a heading
// per key; scalars a key/value table; an array of objects a table with a row per element.
std::string json_tables(const nlohmann::json& value, int heading_level = 4);

}  // namespace glassbench::report_detail
