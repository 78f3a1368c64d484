// The example scenarios of examples/, loaded and compiled, for tests that run over all of them.
#pragma once

#include <filesystem>
#include <string>

#include "footing/scenario.hpp"

namespace footing::test {

/// Calls f(path, scenario, model) for every example scenario.
template <class F>
void for_each_example(const F& f) {
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(FOOTING_SOURCE_DIR) + "/examples")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario sc = load_scenario(entry.path());
    f(entry.path(), sc, compile(sc.model));
  }
}

}  // namespace footing::test
