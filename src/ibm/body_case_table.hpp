#pragma once
// The [[body]] tables of a case file (keys in ibm/body_spec.hpp), through the case-file
// table registry (io/case_file.hpp). Registered by registerFeatureCaseTables().
#include <vector>

#include "ibm/body_spec.hpp"

namespace thermosed::ibm {

// What the parser leaves in CaseSpec::extensions.
struct BodyList {
  std::vector<BodySpec> bodies;
};

void registerBodyCaseTable();

}  // namespace thermosed::ibm
