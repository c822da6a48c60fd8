#pragma once

#include <string>
#include <string_view>
#include <vector>

/// A small reader for the S-expressions of rcssserver's protocol:
/// `(dash 100 30)(turn_neck 10)`, `(say "hello")`, `(init T (version 15))`.
namespace icp::sim {

struct SExp {
  enum class Kind { Atom, String, List };
  Kind kind = Kind::Atom;
  std::string text;         ///< atom or string contents (without quotes)
  std::vector<SExp> items;  ///< list elements

  bool is_atom() const { return kind == Kind::Atom; }
  bool is_list() const { return kind == Kind::List; }
  /// True when this is a list whose first element is the atom `head`.
  bool is_form(std::string_view head) const;
};

struct SExpReadResult {
  std::vector<SExp> forms;  ///< the top-level forms, in order
  std::string error;        ///< empty on success, else what is wrong and where
  bool ok() const { return error.empty(); }
};

/// Limits that keep hostile input cheap.
inline constexpr std::size_t kSExpMaxDepth = 32;
inline constexpr std::size_t kSExpMaxInput = 65536;

/// Reads every top-level form of `text`. A trailing NUL (rcssserver clients
/// send C strings) and whitespace between forms are ignored.
SExpReadResult read_sexps(std::string_view text);

/// Prints a form back (atoms bare, strings quoted, lists in parentheses).
std::string to_string(const SExp& e);

/// Parses a finite number (integer or decimal, optional exponent).
bool parse_number(std::string_view text, double& out);

}  // namespace icp::sim
