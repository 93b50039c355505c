#include "armando/io/csv_snapshot.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "armando/error.hpp"

namespace armando {

namespace {

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = line.find(',', pos);
    out.push_back(line.substr(pos, comma - pos));
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

}  // namespace

long step_in_file_name(const std::filesystem::path& file) {
  const std::string stem = file.stem().string();
  const std::size_t u = stem.rfind('_');
  if (u == std::string::npos || u + 1 >= stem.size()) return -1;
  long step = 0;
  const auto [end, ec] = std::from_chars(stem.data() + u + 1, stem.data() + stem.size(), step);
  return ec == std::errc() && end == stem.data() + stem.size() ? step : -1;
}

ParticleSet read_csv_snapshot(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the CSV snapshot");
  std::string line;
  if (!std::getline(in, line)) throw InputError(file.string() + ": empty CSV snapshot");
  const std::vector<std::string> names = cells_of(line);
  std::vector<std::vector<double>> cols(names.size());
  long lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    const auto cells = cells_of(line);
    if (cells.size() != names.size())
      throw InputError(file.string() + ":" + std::to_string(lineno) + ": " +
                       std::to_string(cells.size()) + " values, the header has " +
                       std::to_string(names.size()));
    for (std::size_t k = 0; k < cells.size(); ++k) {
      double v = 0;
      const auto [end, ec] = std::from_chars(cells[k].data(), cells[k].data() + cells[k].size(), v);
      if (ec != std::errc() || end != cells[k].data() + cells[k].size())
        throw InputError(file.string() + ":" + std::to_string(lineno) + ": column '" + names[k] +
                         "': '" + cells[k] + "' is not a number");
      cols[k].push_back(v);
    }
  }
  const std::size_t n = cols.empty() ? 0 : cols[0].size();
  ParticleSet ps;
  ps.dim = 0;
  for (const char* a : {"x", "y", "z"})
    for (const auto& nm : names) ps.dim += nm == a ? 1 : 0;
  if (ps.dim == 0) throw InputError(file.string() + ": no position column (x)");
  // Extra fields first (their component count from the highest _k column).
  const std::vector<std::string> core = {"x", "y", "z", "vx", "vy",   "vz", "rho",     "p",
                                         "e", "c", "m", "h",  "kind", "id", "material"};
  std::map<std::string, int> extras;
  for (const auto& nm : names) {
    if (std::find(core.begin(), core.end(), nm) != core.end()) continue;
    const std::size_t u = nm.rfind('_');
    int k = -1;
    if (u != std::string::npos && u + 1 < nm.size()) {
      const auto [end, ec] = std::from_chars(nm.data() + u + 1, nm.data() + nm.size(), k);
      if (ec != std::errc() || end != nm.data() + nm.size()) k = -1;
    }
    if (k >= 0)
      extras[nm.substr(0, u)] = std::max(extras[nm.substr(0, u)], k + 1);
    else
      extras[nm] = std::max(extras[nm], 1);
  }
  for (const auto& [name, comps] : extras) ps.add_field(name, comps);
  for (std::size_t i = 0; i < n; ++i) ps.add_real();
  ps.n_real = n;
  for (std::size_t i = 0; i < n; ++i) ps.id[i] = i;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string& nm = names[k];
    const std::vector<double>& c = cols[k];
    std::vector<double>* real = nullptr;
    static const char* axes[3] = {"x", "y", "z"};
    for (int d = 0; d < 3; ++d) {
      if (nm == axes[d]) real = &ps.x[static_cast<std::size_t>(d)];
      if (nm == std::string("v") + axes[d]) real = &ps.v[static_cast<std::size_t>(d)];
    }
    if (nm == "rho") real = &ps.rho;
    if (nm == "p") real = &ps.p;
    if (nm == "e") real = &ps.e;
    if (nm == "c") real = &ps.c;
    if (nm == "m") real = &ps.m;
    if (nm == "h") real = &ps.h;
    if (real) {
      *real = c;
    } else if (nm == "material") {
      for (std::size_t i = 0; i < n; ++i) ps.material[i] = static_cast<int>(c[i]);
    } else if (nm == "kind") {
      for (std::size_t i = 0; i < n; ++i) ps.kind[i] = static_cast<Kind>(static_cast<int>(c[i]));
    } else if (nm == "id") {
      for (std::size_t i = 0; i < n; ++i) ps.id[i] = static_cast<std::uint64_t>(c[i]);
    } else {
      std::string name = nm;
      int comp = 0;
      if (!extras.count(nm)) {
        const std::size_t u = nm.rfind('_');
        name = nm.substr(0, u);
        comp = std::stoi(nm.substr(u + 1));
      }
      ExtraField& f = ps.field(name);
      for (std::size_t i = 0; i < n; ++i)
        f.data[i * static_cast<std::size_t>(f.components) + static_cast<std::size_t>(comp)] = c[i];
    }
  }
  return ps;
}

}  // namespace armando
