#include "ibm/body_toml.hpp"

#include <set>
#include <stdexcept>

namespace thermosed::ibm {

namespace {

std::runtime_error bodyError(int index, const std::string& key, const std::string& what) {
  return std::runtime_error("[[body]] #" + std::to_string(index) + (key.empty() ? "" : " key '" + key + "'") + ": " +
                            what);
}

double number(const toml::node& n, int index, const std::string& key) {
  if (auto v = n.value<double>()) return *v;
  throw bodyError(index, key, "expected a number");
}

Eigen::Vector2d vector2(const toml::node& n, int index, const std::string& key) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 2) throw bodyError(index, key, "expected an array of two numbers");
  return {number((*a)[0], index, key), number((*a)[1], index, key)};
}

std::string text(const toml::node& n, int index, const std::string& key) {
  if (auto v = n.value<std::string>()) return *v;
  throw bodyError(index, key, "expected a string");
}

}  // namespace

BodySpec bodySpecFromToml(const toml::table& t, int index) {
  static const std::set<std::string> known{
      "name", "position", "diameter", "velocity", "angular_velocity", "fluid_inside", "kernel", "marker_spacing",
      "forcing_iterations", "forcing_tolerance", "thermal", "temperature", "heat_flux", "neumann_scheme",
      "probe_spacing", "probe_offset", "heat_flux_dimensionless", "thermal_iterations", "thermal_tolerance", "reference_velocity", "reference_temperature",
      "internal_fluid"};
  for (const auto& [k, v] : t) {
    (void)v;
    if (!known.count(std::string(k.str()))) throw bodyError(index, std::string(k.str()), "unknown key");
  }
  BodySpec s;
  s.name = "body" + std::to_string(index);
  if (!t.contains("position")) throw bodyError(index, "position", "missing");
  if (!t.contains("diameter")) throw bodyError(index, "diameter", "missing");
  for (const auto& [key_, node] : t) {
    const std::string key(key_.str());
    if (key == "name") s.name = text(node, index, key);
    else if (key == "position") s.position = vector2(node, index, key);
    else if (key == "diameter") s.diameter = number(node, index, key);
    else if (key == "velocity") s.velocity = vector2(node, index, key);
    else if (key == "angular_velocity") s.angular_velocity = number(node, index, key);
    else if (key == "fluid_inside") {
      auto b = node.value<bool>();
      if (!b) throw bodyError(index, key, "expected true or false");
      s.fluid_inside = *b;
    } else if (key == "kernel") {
      auto k = parseKernel(text(node, index, key));
      if (!k) throw bodyError(index, key, "expected \"hat2\", \"roma3\", \"peskin4\" or \"cosine4\"");
      s.kernel = *k;
    } else if (key == "marker_spacing") s.marker_spacing = number(node, index, key);
    else if (key == "forcing_iterations") s.forcing_iterations = static_cast<int>(number(node, index, key));
    else if (key == "forcing_tolerance") s.forcing_tolerance = number(node, index, key);
    else if (key == "thermal") {
      const std::string v = text(node, index, key);
      if (v == "none") s.thermal = ThermalCondition::None;
      else if (v == "dirichlet") s.thermal = ThermalCondition::Dirichlet;
      else if (v == "neumann") s.thermal = ThermalCondition::Neumann;
      else throw bodyError(index, key, "expected \"none\", \"dirichlet\" or \"neumann\"");
    } else if (key == "temperature") s.temperature = number(node, index, key);
    else if (key == "heat_flux") s.heat_flux = number(node, index, key);
    else if (key == "neumann_scheme") {
      const std::string v = text(node, index, key);
      if (v == "flux-jump") s.neumann_scheme = NeumannScheme::FluxJump;
      else if (v == "line-source") s.neumann_scheme = NeumannScheme::LineSource;
      else throw bodyError(index, key, "expected \"flux-jump\" or \"line-source\"");
    } else if (key == "probe_spacing") s.probe_spacing = number(node, index, key);
    else if (key == "thermal_iterations") s.thermal_iterations = static_cast<int>(number(node, index, key));
    else if (key == "thermal_tolerance") s.thermal_tolerance = number(node, index, key);
    else if (key == "reference_velocity") s.reference_velocity = number(node, index, key);
    else if (key == "reference_temperature") s.reference_temperature = number(node, index, key);
    else if (key == "internal_fluid") {
      const std::string v = text(node, index, key);
      if (v == "auto") s.internal_fluid = InternalFluid::Auto;
      else if (v == "on") s.internal_fluid = InternalFluid::On;
      else if (v == "off") s.internal_fluid = InternalFluid::Off;
      else throw bodyError(index, key, "expected \"auto\", \"on\" or \"off\"");
    }
  }
  try {
    validateBodySpec(s);
  } catch (const std::runtime_error& e) {
    throw bodyError(index, "", e.what());
  }
  return s;
}

std::vector<BodySpec> bodySpecsFromToml(const toml::table& root) {
  std::vector<BodySpec> out;
  const toml::node* n = root.get("body");
  if (!n) return out;
  const toml::array* arr = n->as_array();
  if (!arr) throw std::runtime_error("'body' must be an array of tables ([[body]])");
  int i = 0;
  for (const toml::node& e : *arr) {
    const toml::table* t = e.as_table();
    if (!t) throw std::runtime_error("'body' must be an array of tables ([[body]])");
    out.push_back(bodySpecFromToml(*t, i++));
  }
  return out;
}

}  // namespace thermosed::ibm
