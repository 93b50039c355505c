// Fixed smoothing lengths (SLE 0): h keeps the value the particles were made with.
#include "armando/smoothing.hpp"

namespace armando {
namespace {

class ConstantSmoothing final : public SmoothingUpdate {
 public:
  static std::vector<ParamSpec> parameters() { return {}; }
  ConstantSmoothing(const Params&, const ModelContext&) {}
  void update(ParticleSet&, const Rates&, double) override {}
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::ConstantSmoothing, "constant", "smoothing lengths never change (SLE 0)")
