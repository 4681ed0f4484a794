#pragma once
// "Save case" after clicks: the case's particles written out one by one, less those the
// window removed and plus those it added, so that `thermosed run` on the saved file starts
// with the particles the window left (at the places they were added, at rest).
#include <Eigen/Core>

#include <set>
#include <string>
#include <vector>

#include "input/case_spec.hpp"

namespace thermosed {

// `text` is the case as TOML (caseTextWithSets) and `spec` the case it reads as. Bodies are
// named by id as a run of `spec` numbers them: [[body]] k is id k, then the particles in
// order. A removed [[body]] leaves the body array; the particles become [[particle]] tables
// (generators dropped) with every property given, lengths in the case's units; each added
// position (lattice units) gets a copy of the first particle, at rest. Throws
// std::runtime_error for text that is not TOML.
std::string caseTextWithParticles(const std::string& text, const CaseSpec& spec,
                                  const std::vector<Eigen::Vector2d>& added, const std::set<int>& removed_ids);

}  // namespace thermosed
