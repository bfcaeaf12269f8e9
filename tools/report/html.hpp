#pragma once
// Small helpers for the self-contained HTML pages of the report and the comparison.
// No DDS participant: it reads and writes files only.

#include <string>

namespace swiftlet::report {

/// Text made safe for HTML element content and attribute values.
inline std::string html_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

/// The stylesheet both pages inline, so that they need no external resource.
inline const char* kReportCss = R"css(
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1100px; color: #222; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.6em; text-align: right; }
th { background: #eee; } td.l, th.l { text-align: left; }
tr.group th { background: #dde6f0; text-align: left; }
.ok { color: #17692b; font-weight: bold; } .bad { color: #a31515; font-weight: bold; }
.note { background: #fff4d6; border: 1px solid #e0c060; padding: 0.5em; }
figure { margin: 1em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #555; }
pre { background: #f6f6f6; padding: 0.5em; overflow-x: auto; }
)css";

}  // namespace swiftlet::report
