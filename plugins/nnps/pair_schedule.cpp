#include "pair_schedule.hpp"

#include <algorithm>

namespace armando::nnps {

void make_pair_schedule(const CellGrid& grid, int dim, int thickness, PairSchedule& out) {
  constexpr int kColours = 6;
  const int t = std::max(thickness, 1);
  const int axis_a = dim - 1, axis_b = dim - 2;  // axis_b < 0 in 1D: one strip
  const int n0 = grid.cells_along(0), n1 = grid.cells_along(1);
  // Slabs and strips are cut from the whole box's grid (a rank's grid is a part of it), so
  // every particle has the item and colour it has in the serial run.
  const int a0 = grid.first_cell(axis_a) / t;
  const int b0 = axis_b >= 0 ? grid.first_cell(axis_b) / t : 0;
  const int na = (grid.first_cell(axis_a) + grid.cells_along(axis_a) - 1) / t - a0 + 1;
  const int nb =
      axis_b >= 0 ? (grid.first_cell(axis_b) + grid.cells_along(axis_b) - 1) / t - b0 + 1 : 1;
  const auto colour = [a0, b0](int a, int b) { return ((a0 + a) % 2) * 3 + (b0 + b) % 3; };

  // Items numbered colour by colour, (a, b) in order within a colour.
  std::vector<std::uint32_t> item_of(static_cast<std::size_t>(na) * static_cast<std::size_t>(nb));
  out.colours.assign(kColours + 1, 0);
  std::uint32_t next = 0;
  for (int c = 0; c < kColours; ++c) {
    out.colours[static_cast<std::size_t>(c)] = next;
    for (int a = 0; a < na; ++a)
      for (int b = 0; b < nb; ++b)
        if (colour(a, b) == c)
          item_of[static_cast<std::size_t>(a) * static_cast<std::size_t>(nb) +
                  static_cast<std::size_t>(b)] = next++;
  }
  out.colours[kColours] = next;

  const std::size_t ncells = grid.cells();
  const auto item_of_cell = [&](std::size_t cell) {
    const int x[3] = {
        static_cast<int>(cell % static_cast<std::size_t>(n0)),
        static_cast<int>((cell / static_cast<std::size_t>(n0)) % static_cast<std::size_t>(n1)),
        static_cast<int>(cell / (static_cast<std::size_t>(n0) * static_cast<std::size_t>(n1)))};
    const int a = (grid.first_cell(axis_a) + x[axis_a]) / t - a0;
    const int b = axis_b >= 0 ? (grid.first_cell(axis_b) + x[axis_b]) / t - b0 : 0;
    return item_of[static_cast<std::size_t>(a) * static_cast<std::size_t>(nb) +
                   static_cast<std::size_t>(b)];
  };
  out.items.assign(static_cast<std::size_t>(next) + 1, 0);
  for (std::size_t cell = 0; cell < ncells; ++cell)
    out.items[item_of_cell(cell) + 1] += grid.cell_start(cell + 1) - grid.cell_start(cell);
  for (std::size_t k = 1; k < out.items.size(); ++k) out.items[k] += out.items[k - 1];

  std::vector<std::uint32_t> cursor(out.items.begin(), out.items.end() - 1);
  out.order.resize(grid.count());
  const Index* sorted = grid.sorted().data();
  for (std::size_t cell = 0; cell < ncells; ++cell) {
    std::uint32_t& at = cursor[item_of_cell(cell)];
    for (std::uint32_t s = grid.cell_start(cell); s < grid.cell_start(cell + 1); ++s)
      out.order[at++] = sorted[s];
  }
}

}  // namespace armando::nnps
