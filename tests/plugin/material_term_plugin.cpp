// A term whose constructor checks its `material` against the case's materials: an error
// only constructing the model finds, for the test that `armando check` finds it as `run` does.
#include <algorithm>
#include <string>
#include <vector>

#include "armando/error.hpp"
#include "armando/term.hpp"

namespace {

class MaterialTerm final : public armando::Term {
 public:
  static std::vector<armando::ParamSpec> parameters() {
    return {armando::ParamSpec::string("material", "the material this term acts on")};
  }
  MaterialTerm(const armando::Params& p, const armando::ModelContext& ctx) {
    const std::string m = p.string("material");
    if (std::find(ctx.materials.begin(), ctx.materials.end(), m) == ctx.materials.end())
      throw armando::InputError("term 'material_term': material '" + m +
                                "' is not one of the case's (" + armando::join(ctx.materials) +
                                ")");
  }
  bool pairwise() const override { return false; }
};

}  // namespace

ARMANDO_REGISTER(MaterialTerm, "material_term", "test term: checks its material when built")
ARMANDO_PLUGIN_LIBRARY()
