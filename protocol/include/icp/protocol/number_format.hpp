#pragma once

#include <string>
#include <string_view>

/// Numbers as the protocol writes and reads them.
namespace icp::protocol {

/// Parses a finite number (integer or decimal, optional sign and exponent);
/// rejects inf, nan, hex and trailing text.
bool parse_number(std::string_view text, double& out);

/// `value` as an int, clamped to int's range (NaN: 0): a message's integer
/// field may hold any number, and casting one beyond int is undefined.
int saturating_int(double value);

/// As rcssserver's streams print server messages: 6 significant digits.
std::string format_number(double value);

/// The shortest text that parses back to exactly `value`: how commands are
/// printed, so that parse(print(command)) == command.
std::string format_exact(double value);

}  // namespace icp::protocol
