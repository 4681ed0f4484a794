#pragma once
// The [[body]] tables of a case file (keys in ibm/body_spec.hpp), a table of the case
// reader (input/case_file.hpp) that src/coupling/features.cpp hands to it.
#include <vector>

#include "ibm/body_spec.hpp"
#include "input/case_file.hpp"

namespace thermosed::ibm {

// What the parser leaves in CaseSpec::extensions.
struct BodyList {
  std::vector<BodySpec> bodies;
};

CaseTable bodyCaseTable();

}  // namespace thermosed::ibm
