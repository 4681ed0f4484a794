#pragma once
// The movable state of every immersed body and particle, owned by the Simulation and
// keyed by a stable id (an id survives removals; the index of a body may not). Structure of
// arrays, so that a step over hundreds of particles streams through plain vectors.
// Modules read positions and velocities from here and write back what they compute:
// the immersed boundary the hydrodynamic force, torque and heat rate; a DEM module the
// contact forces and the new positions. Lattice units (node spacing 1, one step = 1).
#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace thermosed {

class ByteWriter;
class ByteReader;

enum class BodyMotion : std::uint8_t {
  Fixed,       // held in place
  Prescribed,  // moves at its given velocity and angular velocity
  Free,        // moved by the forces on it (particles)
};

enum class ThermalCondition : std::uint8_t { None, Dirichlet, Neumann };
// "none", "dirichlet" or "neumann": the case files' word for it.
const char* thermalConditionName(ThermalCondition c);

// One body's initial values (what add() takes).
struct BodyInit {
  int id = -1;       // -1: the next free id
  std::string name;  // label in bodies.csv; empty: "body<id>"
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  double angle = 0.0, angular_velocity = 0.0;  // [rad], [rad per step], counter-clockwise
  double radius = 1.0;
  double density = 1.0;  // relative to the fluid's rho_0
  BodyMotion motion = BodyMotion::Fixed;
  ThermalCondition thermal = ThermalCondition::None;
  double temperature = 0.0;  // imposed surface temperature (Dirichlet)
  double heat_flux = 0.0;    // imposed flux leaving the surface (Neumann) [T dx/dt], rho c_p = 1
};

class BodyState {
 public:
  // Identity.
  std::vector<int> id;
  std::vector<std::string> name;
  // Kinematics.
  std::vector<Eigen::Vector2d> position, velocity;
  std::vector<double> angle, angular_velocity;
  // Shape and material.
  std::vector<double> radius, density;
  std::vector<BodyMotion> motion;
  // Thermal condition, as imposed.
  std::vector<ThermalCondition> thermal;
  std::vector<double> temperature, heat_flux;
  // Written back each step by the coupling modules (hydrodynamic force and torque on the
  // body, heat given to the fluid per unit depth, the surface's mean temperature).
  std::vector<Eigen::Vector2d> force;
  std::vector<double> torque, heat_rate, surface_temperature;

  std::size_t size() const { return id.size(); }
  bool empty() const { return id.empty(); }

  // Appends a body; returns its index. Throws std::invalid_argument on a duplicate id.
  std::size_t add(const BodyInit& b) {
    const int new_id = b.id >= 0 ? b.id : next_id_;
    if (index_.count(new_id)) throw std::invalid_argument("body id " + std::to_string(new_id) + " is used twice");
    next_id_ = std::max(next_id_, new_id + 1);
    index_[new_id] = size();
    id.push_back(new_id);
    name.push_back(b.name.empty() ? "body" + std::to_string(new_id) : b.name);
    position.push_back(b.position);
    velocity.push_back(b.velocity);
    angle.push_back(b.angle);
    angular_velocity.push_back(b.angular_velocity);
    radius.push_back(b.radius);
    density.push_back(b.density);
    motion.push_back(b.motion);
    thermal.push_back(b.thermal);
    temperature.push_back(b.temperature);
    heat_flux.push_back(b.heat_flux);
    force.push_back(Eigen::Vector2d::Zero());
    torque.push_back(0.0);
    heat_rate.push_back(0.0);
    surface_temperature.push_back(b.temperature);
    return size() - 1;
  }

  // Index of `body_id`, or -1.
  long indexOf(int body_id) const {
    auto it = index_.find(body_id);
    return it == index_.end() ? -1 : static_cast<long>(it->second);
  }

  // Removes the body with `body_id` (the last body takes its index). Returns false if absent.
  bool remove(int body_id) {
    const long i = indexOf(body_id);
    if (i < 0) return false;
    const std::size_t last = size() - 1;
    auto moveLast = [&](auto& v) {
      v[static_cast<std::size_t>(i)] = v[last];
      v.pop_back();
    };
    moveLast(id), moveLast(name), moveLast(position), moveLast(velocity), moveLast(angle), moveLast(angular_velocity);
    moveLast(radius), moveLast(density), moveLast(motion), moveLast(thermal), moveLast(temperature);
    moveLast(heat_flux), moveLast(force), moveLast(torque), moveLast(heat_rate), moveLast(surface_temperature);
    index_.erase(body_id);
    if (static_cast<std::size_t>(i) < size()) index_[id[static_cast<std::size_t>(i)]] = static_cast<std::size_t>(i);
    return true;
  }

  // Every body, its id map and the next free id, in section "body_state" (util/byte_stream.hpp).
  // loadState replaces this state entirely; it throws std::runtime_error on a bad stream and
  // then leaves this state as it was.
  void saveState(ByteWriter& out) const;
  void loadState(ByteReader& in);

 private:
  std::unordered_map<int, std::size_t> index_;
  int next_id_ = 0;
};

}  // namespace thermosed
