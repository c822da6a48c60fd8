#pragma once

/// A visitor from lambdas, one per alternative: std::visit(Overloaded{...}, v).
/// Without a catch-all lambda, a variant alternative nobody handles is a
/// compile error, which is the point.
namespace icp::protocol {

template <typename... Handlers>
struct Overloaded : Handlers... {
  using Handlers::operator()...;
};

}  // namespace icp::protocol
