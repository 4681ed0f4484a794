#include "output/particle_series.hpp"

namespace thermosed {

ParticleSeries::ParticleSeries(const std::filesystem::path& path)
    : csv_(path, {"step", "time", "id", "x", "y", "u", "v", "omega", "temperature", "heat_rate"}) {}

void ParticleSeries::add(const Snapshot& s) {
  const double c = s.dx / s.dt;  // lattice speed -> case units
  for (const ParticleSnapshot& p : s.particles) {
    if (p.fixed) continue;
    csv_.append({CsvAppender::cell(s.step), CsvAppender::cell(s.time), CsvAppender::cell(static_cast<long>(p.id)),
                 CsvAppender::cell(p.position.x() * s.dx), CsvAppender::cell(p.position.y() * s.dx),
                 CsvAppender::cell(p.velocity.x() * c), CsvAppender::cell(p.velocity.y() * c),
                 CsvAppender::cell(p.angular_velocity / s.dt), CsvAppender::cell(p.temperature),
                 CsvAppender::cell(p.heat_rate)});
  }
}

}  // namespace thermosed
