#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

/// S-expressions of the soccer server protocol: `(fullstate 12 (pmode play_on) ...)`.
namespace icp::agent {

struct Sexp {
  bool is_list = false;
  std::string atom;           ///< the token (a name, a number or a "quoted" string), when !is_list
  std::vector<Sexp> items;    ///< the elements, when is_list

  /// Element `i` if this is a list with more than `i` elements.
  const Sexp* at(std::size_t i) const { return is_list && i < items.size() ? &items[i] : nullptr; }
  /// The leading atom of a list (its "head"), or "" .
  std::string_view head() const;
  /// The atom as a number, if it is one.
  std::optional<double> number() const;
};

/// Parses one expression; std::nullopt (and `error` set) on malformed input.
std::optional<Sexp> parse_sexp(std::string_view text, std::string* error = nullptr);

}  // namespace icp::agent
