#include "armando/registry.hpp"

#include "armando/error.hpp"

namespace armando {

const std::vector<std::string>& Registry::categories() {
  static const std::vector<std::string> c = {"kernel",   "eos",    "strength",   "density",
                                             "nnps",     "term",   "integrator", "smoothing",
                                             "boundary", "source", "writer"};
  return c;
}

void Registry::add(Entry e) {
  auto& cat = entries_[e.category];
  auto it = cat.find(e.name);
  if (it != cat.end())
    throw InputError("duplicate model " + e.category + "/" + e.name + ": registered by " +
                     it->second.library + " and again by " + e.library);
  const std::string name = e.name;
  cat.emplace(name, std::move(e));
}

bool Registry::has(const std::string& category, const std::string& name) const {
  auto c = entries_.find(category);
  return c != entries_.end() && c->second.count(name);
}

std::vector<std::string> Registry::names(const std::string& category) const {
  std::vector<std::string> n;
  auto c = entries_.find(category);
  if (c != entries_.end())
    for (const auto& [k, v] : c->second) n.push_back(k);
  return n;
}

const Registry::Entry& Registry::find(const std::string& category, const std::string& name,
                                      const std::string& where) const {
  auto c = entries_.find(category);
  if (c != entries_.end()) {
    auto it = c->second.find(name);
    if (it != c->second.end()) return it->second;
  }
  const auto known = names(category);
  std::string msg =
      (where.empty() ? "" : where + ": ") + category + " '" + name + "' is not a known " + category;
  const std::string near = nearest_match(name, known);
  if (!near.empty()) msg += "; did you mean '" + near + "'?";
  msg += known.empty() ? " (no " + category + " plugin is loaded)" : " known: " + join(known);
  throw InputError(msg);
}

std::vector<const Registry::Entry*> Registry::all() const {
  std::vector<const Entry*> out;
  for (const auto& cat : categories()) {
    auto c = entries_.find(cat);
    if (c == entries_.end()) continue;
    for (const auto& [k, v] : c->second) out.push_back(&v);
  }
  for (const auto& [cat, m] : entries_) {
    bool known = false;
    for (const auto& k : categories()) known = known || k == cat;
    if (!known)
      for (const auto& [k, v] : m) out.push_back(&v);
  }
  return out;
}

}  // namespace armando
