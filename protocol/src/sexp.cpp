#include "icp/protocol/sexp.hpp"

#include "icp/protocol/number_format.hpp"

namespace icp::protocol {

bool SExp::is_form(std::string_view head) const {
  return kind == Kind::List && !items.empty() && items.front().is_atom() &&
         items.front().text == head;
}

std::string_view SExp::head() const {
  if (kind != Kind::List || items.empty() || !items.front().is_atom()) return {};
  return items.front().text;
}

const SExp* SExp::at(std::size_t i) const {
  return kind == Kind::List && i < items.size() ? &items[i] : nullptr;
}

std::optional<double> SExp::number() const {
  double v = 0.0;
  if (kind != Kind::Atom || !parse_number(text, v)) return std::nullopt;
  return v;
}

namespace {

class Reader {
 public:
  explicit Reader(std::string_view t) : text_(t) {}

  SExpReadResult read_all() {
    SExpReadResult r;
    while (true) {
      skip_space();
      if (pos_ >= text_.size()) break;
      SExp e;
      if (!read(e, 0)) {
        r.forms.clear();
        r.error = error_;
        return r;
      }
      r.forms.push_back(std::move(e));
    }
    return r;
  }

 private:
  void skip_space() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\0') {
        ++pos_;
      } else {
        break;
      }
    }
  }

  bool fail(std::string what) {
    error_ = what + " at offset " + std::to_string(pos_);
    return false;
  }

  bool read(SExp& out, std::size_t depth) {
    if (depth > kSExpMaxDepth) return fail("nesting too deep");
    skip_space();
    if (pos_ >= text_.size()) return fail("unexpected end of input");
    const char c = text_[pos_];
    if (c == '(') {
      ++pos_;
      out.kind = SExp::Kind::List;
      while (true) {
        skip_space();
        if (pos_ >= text_.size()) return fail("missing ')'");
        if (text_[pos_] == ')') {
          ++pos_;
          return true;
        }
        SExp item;
        if (!read(item, depth + 1)) return false;
        out.items.push_back(std::move(item));
      }
    }
    if (c == ')') return fail("unexpected ')'");
    if (c == '"') {
      ++pos_;
      out.kind = SExp::Kind::String;
      while (pos_ < text_.size() && text_[pos_] != '"') {
        out.text.push_back(text_[pos_]);
        ++pos_;
      }
      if (pos_ >= text_.size()) return fail("unterminated string");
      ++pos_;
      return true;
    }
    out.kind = SExp::Kind::Atom;
    while (pos_ < text_.size()) {
      const char d = text_[pos_];
      if (d == '(' || d == ')' || d == '"' || d == ' ' || d == '\t' || d == '\n' || d == '\r' ||
          d == '\0') {
        break;
      }
      out.text.push_back(d);
      ++pos_;
    }
    return true;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  std::string error_;
};

}  // namespace

SExpReadResult read_sexps(std::string_view text) {
  if (text.size() > kSExpMaxInput) {
    SExpReadResult r;
    r.error = "message longer than " + std::to_string(kSExpMaxInput) + " bytes";
    return r;
  }
  return Reader(text).read_all();
}

std::optional<SExp> read_sexp(std::string_view text, std::string* error) {
  SExpReadResult r = read_sexps(text);
  if (r.ok() && r.forms.size() != 1) {
    r.error = r.forms.empty() ? "no expression" : "more than one expression";
  }
  if (!r.ok()) {
    if (error) *error = r.error;
    return std::nullopt;
  }
  return std::move(r.forms.front());
}

std::string to_string(const SExp& e) {
  switch (e.kind) {
    case SExp::Kind::Atom:
      return e.text;
    case SExp::Kind::String:
      return "\"" + e.text + "\"";
    case SExp::Kind::List: {
      std::string s = "(";
      for (std::size_t i = 0; i < e.items.size(); ++i) {
        if (i > 0) s += ' ';
        s += to_string(e.items[i]);
      }
      return s + ")";
    }
  }
  return {};
}

}  // namespace icp::protocol
