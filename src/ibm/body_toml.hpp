#pragma once
// [[body]] tables of a case file -> BodySpec (keys listed in ibm/body_spec.hpp).
#include <toml++/toml.h>
#include <vector>

#include "ibm/body_spec.hpp"

namespace thermosed::ibm {

// Parses one [[body]] table; throws std::runtime_error naming the key on an unknown key,
// a wrong type or an impossible value. `index` names the body in messages and defaults.
BodySpec bodySpecFromToml(const toml::table& table, int index);
// All [[body]] tables of a parsed case file (none: empty vector).
std::vector<BodySpec> bodySpecsFromToml(const toml::table& root);

}  // namespace thermosed::ibm
