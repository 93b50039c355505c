// nnps/all_pairs: every other particle is a candidate. O(N^2); the reference the grid is
// tested against, and a fine choice for a few hundred particles.
#include <vector>

#include "armando/neighbours.hpp"

namespace armando {
namespace {

class AllPairs final : public NeighbourSearch {
 public:
  static std::vector<ParamSpec> parameters() { return {}; }
  AllPairs(const Params&, const ModelContext&) {}

  void build(const ParticleSet& ps, double) override {
    count_ = ps.size();
    built_ = true;
  }
  bool needs_rebuild(const ParticleSet& ps, long) const override {
    return !built_ || ps.size() != count_;
  }
  void candidates(const ParticleSet& ps, std::size_t i, std::vector<Index>& out) const override {
    const std::size_t n = ps.size();
    out.reserve(out.size() + n);
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) out.push_back(static_cast<Index>(j));
  }

 private:
  std::size_t count_ = 0;
  bool built_ = false;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::AllPairs, "all_pairs",
                 "every particle pair is a candidate (O(N^2)); the reference for tests")
