#include "bench/accuracy_sweep.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>

#include "input/case_file.hpp"

namespace thermosed {

namespace fs = std::filesystem;

namespace {

struct Reader {
  std::string file;

  [[noreturn]] void fail(const toml::node* n, const std::string& key, const std::string& problem) const {
    std::ostringstream v;
    if (n) {
      if (n->is_table() || n->is_array())
        v << (n->is_table() ? "{...}" : "[...]");
      else
        n->visit([&](auto&& value) { v << value; });
    }
    throw CaseError(file, n ? static_cast<int>(n->source().begin.line) : 0, key, v.str(), problem);
  }

  void onlyKeys(const toml::table& t, const std::string& where, std::initializer_list<const char*> keys) const {
    for (const auto& [k, v] : t) {
      bool known = false;
      for (const char* key : keys) known = known || k.str() == key;
      if (!known) fail(&v, where + std::string(k.str()), "unknown key");
    }
  }

  std::string string(const toml::table& t, const std::string& where, const char* key, bool required) const {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) throw CaseError(file, static_cast<int>(t.source().begin.line), where + key, "", "is required");
      return {};
    }
    if (!n->is_string() || n->as_string()->get().empty()) fail(n, where + key, "must be a non-empty string");
    return n->as_string()->get();
  }

  bool boolean(const toml::table& t, const std::string& where, const char* key, bool fallback) const {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(n, where + key, "must be true or false");
    return n->as_boolean()->get();
  }

  std::vector<std::string> strings(const toml::table& t, const std::string& where, const char* key) const {
    std::vector<std::string> out;
    const toml::node* n = t.get(key);
    if (!n) return out;
    if (!n->is_array()) fail(n, where + key, "must be a list of \"KEY=VALUE\" strings");
    for (const toml::node& e : *n->as_array()) {
      if (!e.is_string() || e.as_string()->get().find('=') == std::string::npos)
        fail(&e, where + key, "must be a list of \"KEY=VALUE\" strings");
      out.push_back(e.as_string()->get());
    }
    return out;
  }

  const toml::array& tables(const toml::node* n, const std::string& key) const {
    if (!n || !n->is_array()) fail(n, key, "must be a list of tables");
    for (const toml::node& e : *n->as_array())
      if (!e.is_table()) fail(&e, key, "must be a list of tables");
    return *n->as_array();
  }

  SweepAxis axis(const std::string& name, const toml::array& options, const std::string& where) const {
    SweepAxis a;
    a.name = name;
    std::set<std::string> labels;
    int defaults = 0;
    for (std::size_t i = 0; i < options.size(); ++i) {
      const toml::table& o = *options[i].as_table();
      const std::string at = where + "[" + std::to_string(i) + "].";
      onlyKeys(o, at, {"label", "set", "quick", "default"});
      SweepOption opt;
      opt.label = string(o, at, "label", true);
      if (!labels.insert(opt.label).second) fail(o.get("label"), at + "label", "appears twice in this axis");
      opt.sets = strings(o, at, "set");
      opt.quick = boolean(o, at, "quick", false);
      opt.is_default = boolean(o, at, "default", false);
      defaults += opt.is_default;
      a.options.push_back(std::move(opt));
    }
    if (a.options.empty()) fail(nullptr, where, "needs at least one option");
    if (defaults != 1)
      throw CaseError(file, 0, where, std::to_string(defaults) + " defaults",
                      "needs exactly one option with default = true (the shipped case's setting)");
    return a;
  }
};

}  // namespace

std::string SweepVariant::label() const {
  std::string s;
  for (const auto& [axis, option] : labels) s += (s.empty() ? "" : " ") + axis + "=" + option;
  return s;
}

Sweep loadSweep(const std::string& path) {
  Reader r{path};
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw CaseError(path, static_cast<int>(e.source().begin.line), "", "", std::string(e.description()));
  }
  r.onlyKeys(root, "", {"storage", "problem"});
  const fs::path folder = fs::path(path).parent_path();
  std::optional<SweepAxis> storage;
  if (root.contains("storage")) storage = r.axis("storage", r.tables(root.get("storage"), "storage"), "storage");

  Sweep sweep;
  sweep.source = path;
  const toml::array& problems = r.tables(root.get("problem"), "problem");
  std::set<std::string> names;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const toml::table& t = *problems[i].as_table();
    const std::string at = "problem[" + std::to_string(i) + "].";
    r.onlyKeys(t, at, {"name", "case", "measure", "set", "quick", "storage", "shipped_storage", "axis"});
    SweepProblem p;
    p.name = r.string(t, at, "name", true);
    if (!names.insert(p.name).second) r.fail(t.get("name"), at + "name", "appears twice");
    const std::string case_file = r.string(t, at, "case", true);
    p.case_path = (folder / case_file).lexically_normal().string();
    if (!fs::is_regular_file(p.case_path)) r.fail(t.get("case"), at + "case", "no such file (" + p.case_path + ")");
    p.measure = r.string(t, at, "measure", true);
    p.sets = r.strings(t, at, "set");
    p.quick = r.boolean(t, at, "quick", true);
    if (const toml::node* axes = t.get("axis")) {
      const toml::array& list = r.tables(axes, at + "axis");
      for (std::size_t k = 0; k < list.size(); ++k) {
        const toml::table& a = *list[k].as_table();
        const std::string where = at + "axis[" + std::to_string(k) + "].";
        r.onlyKeys(a, where, {"name", "option"});
        p.axes.push_back(r.axis(r.string(a, where, "name", true), r.tables(a.get("option"), where + "option"),
                                where + "option"));
      }
    }
    if (storage && r.boolean(t, at, "storage", true)) {
      // A case that ships with another storage than the axis' default names it, so that its
      // shipped row is the case as it is in cases/ (e.g. shipped_storage = "float").
      SweepAxis own = *storage;
      if (const std::string shipped = r.string(t, at, "shipped_storage", false); !shipped.empty()) {
        bool found = false;
        for (SweepOption& o : own.options) found |= (o.is_default = o.label == shipped);
        if (!found) r.fail(t.get("shipped_storage"), at + "shipped_storage", "is not a label of the storage axis");
      }
      p.axes.push_back(std::move(own));
    }
    sweep.problems.push_back(std::move(p));
  }
  return sweep;
}

std::vector<SweepVariant> sweepVariants(const SweepProblem& problem, bool quick) {
  std::vector<SweepVariant> partial = {SweepVariant{}};
  for (const SweepAxis& a : problem.axes) {
    std::vector<SweepVariant> next;
    for (const SweepVariant& v : partial)
      for (const SweepOption& o : a.options) {
        if (quick && !o.quick) continue;
        SweepVariant w = v;
        w.labels.emplace_back(a.name, o.label);
        w.sets.insert(w.sets.end(), o.sets.begin(), o.sets.end());
        w.is_default = (v.labels.empty() || v.is_default) && o.is_default;
        next.push_back(std::move(w));
      }
    partial = std::move(next);
  }
  if (problem.axes.empty()) partial[0].is_default = true;
  std::stable_partition(partial.begin(), partial.end(), [](const SweepVariant& v) { return v.is_default; });
  return partial;
}

}  // namespace thermosed
