#ifndef RAILVBI_TESTS_EVALUATE_SVG_TEXT_H_
#define RAILVBI_TESTS_EVALUATE_SVG_TEXT_H_

// Reading back the SVG figures PLplot writes, for the evaluate tests.

#include <limits>
#include <sstream>
#include <string>

namespace railvbi::svg_text {

inline void AppendUtf8(char32_t c, std::string* out) {
  if (c < 0x80) {
    *out += static_cast<char>(c);
  } else if (c < 0x800) {
    *out += static_cast<char>(0xC0 | (c >> 6));
    *out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    *out += static_cast<char>(0xE0 | (c >> 12));
    *out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    *out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    *out += static_cast<char>(0xF0 | (c >> 18));
    *out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    *out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    *out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

// The text of the SVG's <text> elements, one per line (UTF-8): PLplot writes each character as
// a numeric reference (&#x61;) inside nested <tspan>s.
inline std::string VisibleText(const std::string& svg) {
  std::string text;
  size_t pos = 0;
  while ((pos = svg.find("<text", pos)) != std::string::npos) {
    const size_t end = svg.find("</text>", pos);
    if (end == std::string::npos) break;
    size_t i = svg.find('>', pos) + 1;
    while (i < end) {
      if (svg[i] == '<') {
        i = svg.find('>', i) + 1;
      } else if (svg.compare(i, 3, "&#x") == 0) {
        const size_t semicolon = svg.find(';', i);
        AppendUtf8(
            static_cast<char32_t>(std::stoul(svg.substr(i + 3, semicolon - i - 3), nullptr, 16)),
            &text);
        i = semicolon + 1;
      } else {
        text += svg[i++];
      }
    }
    text += '\n';
    pos = end;
  }
  return text;
}

// The horizontal position (px) of the first <text> element whose text is `text`, NaN if there
// is none: PLplot places each text by the translation of its transform matrix(a b c d e f).
inline double TextX(const std::string& svg, const std::string& text) {
  size_t pos = 0;
  while ((pos = svg.find("<text", pos)) != std::string::npos) {
    const size_t end = svg.find("</text>", pos);
    if (end == std::string::npos) break;
    const std::string element = svg.substr(pos, end - pos + 7);
    pos = end;
    if (VisibleText(element) != text + "\n") continue;
    const size_t matrix = element.find("matrix(");
    if (matrix == std::string::npos) continue;
    std::istringstream numbers(element.substr(matrix + 7));
    double m[4];
    for (double& v : m) numbers >> v;
    double e = 0.0;
    if (numbers >> e) return e;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace railvbi::svg_text

#endif  // RAILVBI_TESTS_EVALUATE_SVG_TEXT_H_
