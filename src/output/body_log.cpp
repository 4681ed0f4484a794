#include "output/body_log.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace thermosed {

namespace {

const std::vector<std::string> kStateColumns = {"step",   "time", "id",     "name",      "x",
                                                "y",      "u",    "v",      "omega",     "fx",
                                                "fy",     "torque", "heat_rate", "surface_temperature", "angle"};

// A name as one CSV cell: quoted when it holds a comma or a quote.
std::string textCell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

void BodyLog::add(long step, double time, const BodyState& b, const std::vector<std::map<std::string, double>>& figures) {
  if (figures.size() != b.size()) throw std::logic_error("bodies.csv: figures for " + std::to_string(figures.size()) +
                                                         " bodies, the state has " + std::to_string(b.size()));
  if (b.empty()) return;
  std::set<std::string> names;
  for (const auto& f : figures)
    for (const auto& [name, v] : f) names.insert(name);
  if (!csv_) {
    std::vector<std::string> columns = kStateColumns;
    columns.insert(columns.end(), names.begin(), names.end());
    csv_ = std::make_unique<CsvAppender>(path_, std::move(columns));
  } else {
    const auto& have = csv_->columns();
    std::vector<std::string> extra;
    for (const std::string& n : names)
      if (std::find(have.begin() + static_cast<long>(kStateColumns.size()), have.end(), n) == have.end()) extra.push_back(n);
    csv_->widen(extra);
  }
  const auto& columns = csv_->columns();
  std::vector<std::string> cells;
  for (std::size_t i = 0; i < b.size(); ++i) {
    using C = CsvAppender;
    cells = {C::cell(step),
             C::cell(time),
             C::cell(static_cast<long>(b.id[i])),
             textCell(b.name[i]),
             C::cell(b.position[i].x()),
             C::cell(b.position[i].y()),
             C::cell(b.velocity[i].x()),
             C::cell(b.velocity[i].y()),
             C::cell(b.angular_velocity[i]),
             C::cell(b.force[i].x()),
             C::cell(b.force[i].y()),
             C::cell(b.torque[i]),
             C::cell(b.heat_rate[i]),
             C::cell(b.surface_temperature[i]),
             C::cell(b.angle[i])};
    for (std::size_t c = kStateColumns.size(); c < columns.size(); ++c) {
      auto it = figures[i].find(columns[c]);
      cells.push_back(it == figures[i].end() ? std::string() : C::cell(it->second));
    }
    csv_->append(cells);
  }
}

}  // namespace thermosed
