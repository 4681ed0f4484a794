#include "gui/live_edit.hpp"

#include "coupling/features.hpp"
#include "coupling/live_particles.hpp"
#include "input/case_file.hpp"

namespace thermosed {

namespace {

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

bool sameBoundaryKinds(const DomainBoundaries& a, const DomainBoundaries& b) {
  for (int s = 0; s < 4; ++s) {
    if (a.flow[s].kind != b.flow[s].kind || a.flow[s].parabolic != b.flow[s].parabolic) return false;
    if (a.thermal[s].kind != b.thermal[s].kind) return false;
  }
  return true;
}

}  // namespace

std::string rebuildReason(const LatticeConfig& now, const LatticeConfig& next) {
  if (now.nx != next.nx || now.ny != next.ny) return "the resolution (domain.nx, domain.ny)";
  if (now.precision != next.precision) return "fluid.precision";
  if (now.collision != next.collision || now.thermal_collision != next.thermal_collision) return "the collision model";
  if (now.trt_magic != next.trt_magic || now.thermal_trt_magic != next.thermal_trt_magic) return "the TRT magic parameter";
  if (now.thermal != next.thermal) return "heat on or off";
  if (now.reference_temperature != next.reference_temperature) return "heat.reference_temperature";
  if (now.external_force_field != next.external_force_field || now.heat_source_field != next.heat_source_field)
    return "the immersed bodies";
  if (!sameBoundaryKinds(now.boundaries, next.boundaries)) return "the kind of a boundary";
  return {};
}

Run::Change liveChange(const LatticeConfig& next) {
  return [next](Simulation& sim) {
    Lattice& lattice = sim.lattice();
    lattice.setFlowRelaxation(next.tau_f);
    lattice.setThermalRelaxation(next.tau_g);
    lattice.setBuoyancy(next.buoyancy);
    lattice.setBodyForce(next.body_force);
    lattice.setBoundaries(next.boundaries);
  };
}

EditOutcome evaluateEdit(const std::string& case_path, const std::vector<std::string>& sets, const std::string& edit,
                         const LatticeSetup& current_setup, const CaseSpec* current_spec, const CaseSchema* schema) {
  EditOutcome out;
  std::vector<std::string> all = sets;
  all.push_back(edit);
  try {
    out.spec = loadCase(case_path, all, schema ? *schema : caseSchema());
    out.setup = convertUnits(out.spec);
  } catch (const CaseError& e) {
    out.message = e.what();
    return out;
  }
  out.accepted = true;
  const std::string key = edit.substr(0, edit.find('='));
  // Only the lattice's own parameters change live; bodies, particles, the domain and the
  // initial state are built once, so an edit of theirs rebuilds.
  const bool lattice_table = startsWith(key, "fluid.") || startsWith(key, "heat.") || startsWith(key, "boundary.") ||
                             startsWith(key, "run.") || startsWith(key, "render.") || startsWith(key, "output.");
  const bool particle_key = isLiveParticleKey(key);
  std::string why = lattice_table ? rebuildReason(current_setup.lattice, out.setup.lattice)
                    : particle_key ? (current_spec ? particleRebuildReason(*current_spec, out.spec) : key)
                                   : key;
  // A new time step rescales every lattice speed and force the modules were built with
  // (particle gravity, prescribed motion): those are not live.
  if (why.empty() && out.setup.dt != current_setup.dt) why = "the time step dt";
  out.particles_live = particle_key && why.empty();
  if (!why.empty()) {
    out.needs_rebuild = true;
    out.message = "changing " + why + " needs a rebuild: the run restarts from its initial state, other edits kept";
  }
  return out;
}

}  // namespace thermosed
