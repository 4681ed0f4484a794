#include "coupling/features.hpp"

#include "ibm/body_case_table.hpp"
#include "ibm/immersed_bodies.hpp"
#include "ibm/immersed_body_setup.hpp"

namespace thermosed {

namespace {

// [[body]]: immersed cylinders, held or moving at a prescribed velocity (src/ibm/). Each body
// joins the simulation's body state; the module keeps its numerics by id.
Feature immersedBodies() {
  Feature f;
  f.name = "immersed_bodies";
  f.tables = {ibm::bodyCaseTable()};
  f.build = [](const CaseSpec& spec, const LatticeSetup& setup, SimulationParts& parts) {
    const auto* list = spec.extensions.find<ibm::BodyList>();
    if (!list || list->bodies.empty()) return;
    std::vector<ibm::ImmersedBody> bodies = ibm::addImmersedBodies(list->bodies, setup.lattice, parts.bodies);
    parts.modules.push_back(std::make_unique<ibm::ImmersedBodies>(std::move(bodies), setup.lattice));
  };
  return f;
}

}  // namespace

const std::vector<Feature>& features() {
  static const std::vector<Feature> all = {immersedBodies()};
  return all;
}

const CaseSchema& caseSchema() {
  static const CaseSchema schema = [] {
    CaseSchema s;
    for (const Feature& f : features())
      for (const CaseTable& t : f.tables) s.tables.push_back(t);
    return s;
  }();
  return schema;
}

}  // namespace thermosed
