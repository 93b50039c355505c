// Shared by the kernels of this library: the case's dimension, checked once at construction.
#pragma once

#include <string>

#include "armando/error.hpp"
#include "armando/registry.hpp"

namespace armando::kernels {

// The normalisation constants exist for 1, 2 and 3 dimensions only.
inline int checked_dimension(const ModelContext& ctx, const std::string& kernel) {
  if (ctx.dim < 1 || ctx.dim > 3)
    throw InputError("kernel '" + kernel + "': dimension " + std::to_string(ctx.dim) +
                     " is not supported (1, 2 or 3)");
  return ctx.dim;
}

}  // namespace armando::kernels
