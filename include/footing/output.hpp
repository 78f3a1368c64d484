// What users read: the JSON documents and text tables of the analysis results.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "footing/pose.hpp"

namespace footing {

/// The pose document of `footing pose --format json` (docs/cli.md): q, status, message, pose,
/// contacts, body_contact, seed_case.
nlohmann::ordered_json to_json(const Pose& pose);

/// The same as a table a person reads in a terminal.
std::string to_table(const Model& model, const Pose& pose);

/// One line naming the terrain and its parameters ("slope θ = 20°").
std::string describe(const Terrain& terrain);

}  // namespace footing
