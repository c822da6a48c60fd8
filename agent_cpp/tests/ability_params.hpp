#pragma once

#include <cstdio>
#include <initializer_list>

#include "icp/agent/blackboard/layout.hpp"

/// Blackboard command parameters and commands for the tests, as a
/// controller writes them.
namespace icp::agent::testing {

inline bb::Param num(double v) {
  bb::Param p;
  p.kind = bb::Param::kFloat;
  p.x = v;
  return p;
}

inline bb::Param pt(double x, double y) {
  bb::Param p;
  p.kind = bb::Param::kPoint;
  p.x = x;
  p.y = y;
  return p;
}

inline bb::Param atom(const char* a) {
  bb::Param p;
  p.kind = bb::Param::kAtom;
  std::snprintf(p.atom, sizeof p.atom, "%s", a);
  return p;
}

inline bb::Command command(const char* name, std::initializer_list<bb::Param> params) {
  bb::Command c;
  std::snprintf(c.ability, sizeof c.ability, "%s", name);
  for (const auto& p : params) c.params[c.num_params++] = p;
  return c;
}

}  // namespace icp::agent::testing
