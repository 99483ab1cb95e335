// Escaping text for HTML and XML: the report's pages (experiments/) and check's JUnit report
// (compare/) quote paths and labels in markup. Depends on the standard library only.
#pragma once

#include <string>
#include <string_view>

namespace glassbench {

// `text` with & < > " ' written as entities, safe in element text and in quoted attributes of
// HTML and XML alike; control characters other than tab, newline and carriage return, which XML
// 1.0 does not admit, become '?'.
std::string markup_escape(std::string_view text);

}  // namespace glassbench
