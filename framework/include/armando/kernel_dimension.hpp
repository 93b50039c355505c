// For kernel plugins (the built-in ones and yours): the case's dimension, checked once at
// construction against the dimensions whose normalisation the kernel knows.
#pragma once

#include <string>

#include "armando/error.hpp"
#include "armando/registry.hpp"

namespace armando::kernels {

// ctx.dim when lo <= ctx.dim <= hi, else an InputError naming the kernel and the dimensions
// it supports.
inline int checked_dimension(const ModelContext& ctx, const std::string& kernel, int lo = 1,
                             int hi = 3) {
  if (ctx.dim < lo || ctx.dim > hi) {
    std::string supported;
    for (int d = lo; d <= hi; ++d)
      supported += std::to_string(d) + (d == hi ? "" : d + 1 == hi ? " or " : ", ");
    throw InputError("kernel '" + kernel + "': dimension " + std::to_string(ctx.dim) +
                     " is not supported (" + supported + ")");
  }
  return ctx.dim;
}

}  // namespace armando::kernels
