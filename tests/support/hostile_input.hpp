// Hostile input shared by the readers' tests and the command line's: the documents themselves,
// and the InputError a reader must answer with.
#pragma once

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <exception>
#include <string>

#include "footing/scenario.hpp"

namespace footing::test {

/// Nine maps of nine aliases of the one before: 9^9 nodes when expanded, from under a kilobyte.
inline std::string billion_laughs() {
  std::string yaml = "l0: &l0 {a: lol, b: lol, c: lol, d: lol, e: lol, f: lol, g: lol, h: lol}\n";
  for (int i = 1; i <= 9; ++i) {
    yaml += fmt::format("l{0}: &l{0} {{", i);
    for (int k = 0; k < 9; ++k) yaml += fmt::format("{}k{}: *l{}", k ? ", " : "", k, i - 1);
    yaml += "}\n";
  }
  return yaml;
}

/// The InputError `load()` throws; a test failure when it throws nothing or anything else.
template <class Load>
InputError refused_by(Load load) {
  try {
    load();
  } catch (const InputError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not bad input but " << e.what();
    return InputError("", 0, "", "");
  }
  ADD_FAILURE() << "accepted";
  return InputError("", 0, "", "");
}

}  // namespace footing::test
