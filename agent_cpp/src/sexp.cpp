#include "icp/agent/sexp.hpp"

#include <cctype>
#include <charconv>
#include <cstdlib>

namespace icp::agent {

std::string_view Sexp::head() const {
  if (!is_list || items.empty() || items[0].is_list) return {};
  return items[0].atom;
}

std::optional<double> Sexp::number() const {
  if (is_list || atom.empty()) return std::nullopt;
  const char* b = atom.c_str();
  char* e = nullptr;
  const double v = std::strtod(b, &e);
  if (e == b || *e != '\0') return std::nullopt;
  return v;
}

namespace {

struct Parser {
  std::string_view s;
  std::size_t i = 0;
  std::string error;

  void skip() {
    while (i < s.size() && (std::isspace(static_cast<unsigned char>(s[i])) || s[i] == '\0')) ++i;
  }

  bool parse(Sexp& out, int depth) {
    if (depth > 64) {
      error = "nesting deeper than 64";
      return false;
    }
    skip();
    if (i >= s.size()) {
      error = "unexpected end of message";
      return false;
    }
    if (s[i] == '(') {
      ++i;
      out.is_list = true;
      for (;;) {
        skip();
        if (i >= s.size()) {
          error = "missing ')'";
          return false;
        }
        if (s[i] == ')') {
          ++i;
          return true;
        }
        out.items.emplace_back();
        if (!parse(out.items.back(), depth + 1)) return false;
      }
    }
    if (s[i] == ')') {
      error = "unexpected ')' at offset " + std::to_string(i);
      return false;
    }
    if (s[i] == '"') {
      const std::size_t start = i++;
      while (i < s.size() && s[i] != '"') ++i;
      if (i >= s.size()) {
        error = "unterminated string";
        return false;
      }
      ++i;
      out.atom = std::string(s.substr(start, i - start));
      return true;
    }
    const std::size_t start = i;
    while (i < s.size() && s[i] != '(' && s[i] != ')' && !std::isspace(static_cast<unsigned char>(s[i])) &&
           s[i] != '\0')
      ++i;
    out.atom = std::string(s.substr(start, i - start));
    return true;
  }
};

}  // namespace

std::optional<Sexp> parse_sexp(std::string_view text, std::string* error) {
  Parser p{text, 0, {}};
  Sexp out;
  if (!p.parse(out, 0)) {
    if (error) *error = p.error;
    return std::nullopt;
  }
  p.skip();
  if (p.i != text.size()) {
    if (error) *error = "trailing text after the expression";
    return std::nullopt;
  }
  return out;
}

}  // namespace icp::agent
