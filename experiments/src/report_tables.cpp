#include <algorithm>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "glassbench/core/markup.h"

#include "report_detail.h"

namespace glassbench::report_detail {

namespace {

using nlohmann::json;
using Cells = std::vector<std::pair<std::string, json>>;

// Object members flattened to dotted keys ("abs.mean"); anything else is one cell.
void flatten(const json& value, const std::string& prefix, Cells& out) {
    if (!value.is_object() || value.empty()) {
        out.emplace_back(prefix, value);
        return;
    }
    for (const auto& [key, inner] : value.items()) flatten(inner, prefix.empty() ? key : prefix + "." + key, out);
}

bool all_objects(const json& container) {
    return !container.empty() &&
           std::all_of(container.begin(), container.end(), [](const json& v) { return v.is_object() && !v.empty(); });
}

// Levels of object nesting: 0 for a scalar or an array, 1 for an object of scalars.
int depth(const json& value) {
    if (!value.is_object()) return 0;
    int inner = 0;
    for (const auto& v : value) inner = std::max(inner, depth(v));
    return 1 + inner;
}

// One row per (name, object), one column per flattened key in first-seen order.
std::string rows_table(const std::vector<std::pair<std::string, const json*>>& rows, bool row_names) {
    std::vector<Cells> cells(rows.size());
    std::vector<std::string> columns;
    for (std::size_t r = 0; r < rows.size(); ++r) {
        flatten(*rows[r].second, "", cells[r]);
        for (const auto& c : cells[r])
            if (std::find(columns.begin(), columns.end(), c.first) == columns.end()) columns.push_back(c.first);
    }
    std::string html = "<table><thead><tr>";
    if (row_names) html += "<th></th>";
    for (const auto& c : columns) html += "<th>" + html_escape(c) + "</th>";
    html += "</tr></thead><tbody>\n";
    for (std::size_t r = 0; r < rows.size(); ++r) {
        html += "<tr>";
        if (row_names) html += "<th>" + html_escape(rows[r].first) + "</th>";
        for (const auto& c : columns) {
            const auto it = std::find_if(cells[r].begin(), cells[r].end(), [&](const auto& x) { return x.first == c; });
            html += "<td>" + (it == cells[r].end() ? std::string() : html_escape(cell_text(it->second))) + "</td>";
        }
        html += "</tr>\n";
    }
    return html + "</tbody></table>\n";
}

std::string heading(const std::string& text, int level) {
    const int h = std::min(level, 6);
    return fmt::format("<h{0}>{1}</h{0}>\n", h, html_escape(text));
}

}  // namespace

std::string html_escape(std::string_view text) { return markup_escape(text); }

std::string cell_text(const json& value) {
    if (value.is_null()) return "\u2014";
    if (value.is_string()) return value.get<std::string>();
    if (value.is_number_float()) return fmt::format("{:.4g}", value.get<double>());
    if (value.is_array() && std::none_of(value.begin(), value.end(), [](const json& v) { return v.is_structured(); })) {
        std::string out;
        for (const auto& v : value) out += (out.empty() ? "" : ", ") + cell_text(v);
        return out;
    }
    return value.dump();
}

std::string json_tables(const json& value, int heading_level) {
    if (value.is_array() && all_objects(value)) {
        std::vector<std::pair<std::string, const json*>> rows;
        for (const auto& v : value) rows.emplace_back("", &v);
        return rows_table(rows, false);
    }
    if (!value.is_object()) return "<p>" + html_escape(cell_text(value)) + "</p>\n";
    if (all_objects(value) && depth(value) == 2) {
        std::vector<std::pair<std::string, const json*>> rows;
        for (const auto& [key, v] : value.items()) rows.emplace_back(key, &v);
        return rows_table(rows, true);
    }
    std::string scalars, nested;
    for (const auto& [key, v] : value.items()) {
        if (v.is_object() || (v.is_array() && all_objects(v)))
            nested += heading(key, heading_level) + json_tables(v, heading_level + 1);
        else
            scalars += "<tr><th>" + html_escape(key) + "</th><td>" + html_escape(cell_text(v)) + "</td></tr>\n";
    }
    return (scalars.empty() ? "" : "<table class=\"kv\">\n" + scalars + "</table>\n") + nested;
}

}  // namespace glassbench::report_detail
