#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

/// The one reader and writer of the S-expressions of rcssserver's protocol,
/// for both directions: `(dash 100 30)(turn_neck 10)`, `(say "hello")`,
/// `(fullstate 12 (pmode play_on) ((b) 0 0 0 0) ...)`.
namespace icp::protocol {

struct SExp {
  enum class Kind { Atom, String, List };
  Kind kind = Kind::Atom;
  std::string text;         ///< atom or string contents (without quotes)
  std::vector<SExp> items;  ///< list elements

  bool is_atom() const { return kind == Kind::Atom; }
  bool is_string() const { return kind == Kind::String; }
  bool is_list() const { return kind == Kind::List; }
  /// True when this is a list whose first element is the atom `head`.
  bool is_form(std::string_view head) const;
  /// The leading atom of a list, or "" (not a list, empty, or a list first).
  std::string_view head() const;
  /// Element `i` of a list, or nullptr.
  const SExp* at(std::size_t i) const;
  /// The atom as a finite number (see parse_number), if it is one.
  std::optional<double> number() const;

  bool operator==(const SExp&) const = default;
};

struct SExpReadResult {
  std::vector<SExp> forms;  ///< the top-level forms, in order
  std::string error;        ///< empty on success, else what is wrong and where
  bool ok() const { return error.empty(); }
};

/// Limits that keep hostile input cheap.
inline constexpr std::size_t kSExpMaxDepth = 32;
inline constexpr std::size_t kSExpMaxInput = 65536;

/// Reads every top-level form of `text`. A trailing NUL (rcssserver peers
/// send C strings) and whitespace between forms are ignored.
SExpReadResult read_sexps(std::string_view text);

/// Reads exactly one form (one server message); nullopt and `error` set
/// when `text` is malformed or holds no form or more than one.
std::optional<SExp> read_sexp(std::string_view text, std::string* error = nullptr);

/// Prints a form back (atoms bare, strings quoted, lists in parentheses);
/// read_sexps(to_string(e)) gives `e` again.
std::string to_string(const SExp& e);

}  // namespace icp::protocol
