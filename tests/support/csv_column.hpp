// Column `name` of every row of a CSV snapshot, for tests that read the csv writer's output.
#pragma once

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace armando::testing {

inline std::vector<double> column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  std::istringstream head(line);
  int col = -1;
  for (int k = 0; std::getline(head, cell, ','); ++k)
    if (cell == name) col = k;
  EXPECT_GE(col, 0) << name << " not in " << line;
  std::vector<double> v;
  while (col >= 0 && std::getline(in, line)) {
    std::istringstream row(line);
    for (int k = 0; std::getline(row, cell, ','); ++k)
      if (k == col) v.push_back(std::stod(cell));
  }
  return v;
}

}  // namespace armando::testing
