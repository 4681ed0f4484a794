#include "sim/body_state.hpp"

#include <span>

#include "util/byte_stream.hpp"

namespace thermosed {

const char* thermalConditionName(ThermalCondition c) {
  switch (c) {
    case ThermalCondition::None: return "none";
    case ThermalCondition::Dirichlet: return "dirichlet";
    case ThermalCondition::Neumann: return "neumann";
  }
  return "?";
}

namespace {

constexpr const char* kSection = "body_state";
constexpr std::uint32_t kVersion = 1;

// Eigen vectors as flat (x, y) pairs: the stream takes arrays of scalars only.
void writeVectors(ByteWriter& out, const std::vector<Eigen::Vector2d>& v) {
  std::vector<double> flat;
  flat.reserve(2 * v.size());
  for (const Eigen::Vector2d& p : v) flat.push_back(p.x()), flat.push_back(p.y());
  out.writeArray(flat);
}

std::vector<Eigen::Vector2d> readVectors(ByteReader& in, std::size_t count) {
  std::vector<double> flat(2 * count);
  in.readInto(std::span(flat));
  std::vector<Eigen::Vector2d> v(count);
  for (std::size_t i = 0; i < count; ++i) v[i] = {flat[2 * i], flat[2 * i + 1]};
  return v;
}

template <class T>
std::vector<T> readExactly(ByteReader& in, std::size_t count) {
  std::vector<T> v(count);
  in.readInto(std::span(v));
  return v;
}

}  // namespace

void BodyState::saveState(ByteWriter& out) const {
  out.beginSection(kSection, kVersion);
  out.write(static_cast<std::uint64_t>(size()));
  out.write(static_cast<std::int32_t>(next_id_));
  out.writeArray(id);
  for (const std::string& n : name) out.writeString(n);
  writeVectors(out, position);
  writeVectors(out, velocity);
  out.writeArray(angle);
  out.writeArray(angular_velocity);
  out.writeArray(radius);
  out.writeArray(density);
  out.writeArray(motion);
  out.writeArray(thermal);
  out.writeArray(temperature);
  out.writeArray(heat_flux);
  writeVectors(out, force);
  out.writeArray(torque);
  out.writeArray(heat_rate);
  out.writeArray(surface_temperature);
}

void BodyState::loadState(ByteReader& in) {
  in.expectSection(kSection, kVersion);
  // Read into a new state, so that a stream failing halfway leaves this one untouched.
  BodyState s;
  const auto n = static_cast<std::size_t>(in.read<std::uint64_t>());
  s.next_id_ = in.read<std::int32_t>();
  s.id = readExactly<int>(in, n);
  for (std::size_t i = 0; i < n; ++i) s.name.push_back(in.readString());
  s.position = readVectors(in, n);
  s.velocity = readVectors(in, n);
  s.angle = readExactly<double>(in, n);
  s.angular_velocity = readExactly<double>(in, n);
  s.radius = readExactly<double>(in, n);
  s.density = readExactly<double>(in, n);
  s.motion = readExactly<BodyMotion>(in, n);
  s.thermal = readExactly<ThermalCondition>(in, n);
  s.temperature = readExactly<double>(in, n);
  s.heat_flux = readExactly<double>(in, n);
  s.force = readVectors(in, n);
  s.torque = readExactly<double>(in, n);
  s.heat_rate = readExactly<double>(in, n);
  s.surface_temperature = readExactly<double>(in, n);
  for (std::size_t i = 0; i < n; ++i)
    if (!s.index_.emplace(s.id[i], i).second)
      throw std::runtime_error("body state: body id " + std::to_string(s.id[i]) + " appears twice in the stream");
  *this = std::move(s);
}

}  // namespace thermosed
