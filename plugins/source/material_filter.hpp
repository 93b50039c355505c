// Which materials a source heats: the `materials` parameter (names; empty = all).
#pragma once

#include <string>
#include <vector>

#include "armando/params.hpp"
#include "armando/registry.hpp"

namespace armando::sources {

class MaterialFilter {
 public:
  static ParamSpec parameter() {
    return ParamSpec::strings("materials", "materials heated (names; empty: every material)")
        .def(std::vector<std::string>{});
  }
  MaterialFilter(const Params& p, const ModelContext& ctx) {
    const auto& names = p.strings("materials");
    if (names.empty()) return;
    heated_.assign(ctx.materials.size(), false);
    for (const auto& n : names) {
      bool found = false;
      for (std::size_t k = 0; k < ctx.materials.size(); ++k)
        if (ctx.materials[k] == n) heated_[k] = found = true;
      if (!found)
        p.fail("materials", "no material named '" + n + "'; materials: " + join(ctx.materials));
    }
  }
  bool heats(int material) const {
    return heated_.empty() ||
           (material >= 0 && static_cast<std::size_t>(material) < heated_.size() &&
            heated_[static_cast<std::size_t>(material)]);
  }
  // Material indices heated (all of `count` when no filter).
  std::vector<int> indices(std::size_t count) const {
    std::vector<int> out;
    for (std::size_t k = 0; k < count; ++k)
      if (heats(static_cast<int>(k))) out.push_back(static_cast<int>(k));
    return out;
  }

 private:
  std::vector<bool> heated_;
};

}  // namespace armando::sources
