// A CSV file with one header line read into columns of doubles (tests of the CSV outputs).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace armando::testing {

struct CsvTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> lines;  // the data lines as written
  std::size_t col(const std::string& n) const {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == n) return k;
    return static_cast<std::size_t>(-1);
  }
  double at(std::size_t row, const std::string& n) const { return rows.at(row).at(col(n)); }
};

inline std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

inline CsvTable read_csv(const std::filesystem::path& file) {
  CsvTable t;
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) return t;
  t.names = split_csv(line);
  while (std::getline(in, line)) {
    t.lines.push_back(line);
    std::vector<double> row;
    for (const auto& c : split_csv(line)) row.push_back(std::strtod(c.c_str(), nullptr));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace armando::testing
