#include "ibm/body_case_table.hpp"

#include <stdexcept>

#include "input/case_file.hpp"

namespace thermosed::ibm {

namespace {

void parseBody(TableReader& t, CaseSpec& spec) {
  BodyList& list = spec.extensions.get<BodyList>();
  BodySpec b;
  b.name = "body" + std::to_string(list.bodies.size());
  t.read("name", b.name);
  Eigen::Vector2d frac;
  const bool by_fraction = t.read("position_fraction", frac);
  if (by_fraction) {
    t.forbid("position", "position_fraction gives the centre already");
    b.position = {frac.x() * (spec.nx - 1), frac.y() * (spec.ny - 1)};
  } else {
    t.require("position");
    t.read("position", b.position);
  }
  // Default diameter: fluid.length_scale when the case gives it (the body sets the scale).
  if (!t.readPositive("diameter", b.diameter)) {
    if (!spec.origins.count("fluid.length_scale")) t.require("diameter");
    b.diameter = spec.fluid.length_scale;
  }
  t.read("velocity", b.velocity);
  t.read("angular_velocity", b.angular_velocity);
  t.read("fluid_inside", b.fluid_inside);
  t.readEnum("kernel", b.kernel,
             {{"hat2", DeltaKernel::Hat2}, {"roma3", DeltaKernel::Roma3}, {"peskin4", DeltaKernel::Peskin4},
              {"cosine4", DeltaKernel::Cosine4}});
  t.readPositive("marker_spacing", b.marker_spacing);
  t.readPositive("forcing_iterations", b.forcing_iterations);
  t.readNonNegative("forcing_tolerance", b.forcing_tolerance);
  t.readEnum("thermal", b.thermal,
             {{"none", ThermalCondition::None}, {"dirichlet", ThermalCondition::Dirichlet},
              {"neumann", ThermalCondition::Neumann}});
  t.read("temperature", b.temperature);
  t.read("heat_flux", b.heat_flux);
  double qd = 0.0;
  if (t.read("heat_flux_dimensionless", qd)) {
    t.forbid("heat_flux", "heat_flux_dimensionless sets the flux");
    b.heat_flux_dimensionless = qd;
  }
  t.readEnum("neumann_scheme", b.neumann_scheme,
             {{"flux-jump", NeumannScheme::FluxJump}, {"line-source", NeumannScheme::LineSource}});
  t.readPositive("probe_spacing", b.probe_spacing);
  t.read("probe_offset", b.probe_offset);
  t.readPositive("thermal_iterations", b.thermal_iterations);
  t.readNonNegative("thermal_tolerance", b.thermal_tolerance);
  t.readNonNegative("reference_velocity", b.reference_velocity);
  t.read("reference_temperature", b.reference_temperature);
  t.readEnum("internal_fluid", b.internal_fluid,
             {{"auto", InternalFluid::Auto}, {"on", InternalFluid::On}, {"off", InternalFluid::Off}});
  if (b.thermal != ThermalCondition::None && !spec.heat.enabled)
    t.fail("thermal", "needs a [heat] table (the case has no temperature field)");
  const double R = 0.5 * b.diameter;
  if (!b.fluid_inside && (b.position.x() + R < 0 || b.position.x() - R > spec.nx - 1 || b.position.y() + R < 0 ||
                          b.position.y() - R > spec.ny - 1))
    t.fail("position", "puts the body outside the domain");
  try {
    validateBodySpec(b);
  } catch (const std::runtime_error& e) {
    t.fail("diameter", e.what());
  }
  list.bodies.push_back(b);
}

void bodiesToJson(const CaseSpec& spec, Json& out) {
  const BodyList* list = spec.extensions.find<BodyList>();
  if (!list) return;
  Json arr = Json::array();
  for (const BodySpec& b : list->bodies) {
    Json j = Json::object();
    j["name"] = b.name;
    j["position"] = Json(Json::Array{Json(b.position.x()), Json(b.position.y())});
    j["diameter"] = b.diameter;
    j["velocity"] = Json(Json::Array{Json(b.velocity.x()), Json(b.velocity.y())});
    j["angular_velocity"] = b.angular_velocity;
    j["fluid_inside"] = b.fluid_inside;
    j["kernel"] = kernelName(b.kernel);
    j["marker_spacing"] = b.marker_spacing;
    j["forcing_iterations"] = b.forcing_iterations;
    j["forcing_tolerance"] = b.forcing_tolerance;
    j["thermal"] = thermalConditionName(b.thermal);
    j["temperature"] = b.temperature;
    j["heat_flux"] = b.heat_flux;
    if (b.heat_flux_dimensionless) j["heat_flux_dimensionless"] = *b.heat_flux_dimensionless;
    j["neumann_scheme"] = b.neumann_scheme == NeumannScheme::FluxJump ? "flux-jump" : "line-source";
    j["probe_spacing"] = b.probe_spacing;
    j["probe_offset"] = b.probeOffset();
    j["thermal_iterations"] = b.thermal_iterations;
    j["thermal_tolerance"] = b.thermal_tolerance;
    j["reference_velocity"] = b.reference_velocity;
    j["reference_temperature"] = b.reference_temperature;
    arr.push_back(j);
  }
  out["body"] = arr;
}

}  // namespace

CaseTable bodyCaseTable() { return {"body", /*array=*/true, parseBody, bodiesToJson, nullptr}; }

}  // namespace thermosed::ibm
