#pragma once

/// A visitor from lambdas, one per alternative: std::visit(Overloaded{...}, v).
/// Without a catch-all lambda, a variant alternative nobody handles is a
/// compile error, which is the point.
namespace icp::protocol {

template <typename... Handlers>
struct Overloaded : Handlers... {
  using Handlers::operator()...;
};
// Spelled out for compilers without C++20's aggregate deduction (clang < 17,
// which builds the fuzz harness).
template <typename... Handlers>
Overloaded(Handlers...) -> Overloaded<Handlers...>;

}  // namespace icp::protocol
