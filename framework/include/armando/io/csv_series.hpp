// A CSV time series that grows during the run (statistics.csv, probe_<name>.csv).
//
// Each append is handed to the kernel with write(2) at once, so a run that crashes or is
// killed leaves every row written before it. A restart that continues the folder keeps the
// rows up to its step and drops the later ones (written after the checkpoint it continues
// from) and any torn last line, so the series has each step once. The header is the first
// line; a continued file with another header is an InputError (the columns changed).
#pragma once

#include <filesystem>
#include <string>

namespace armando {

class CsvSeries {
 public:
  // Create `file` with `header` (no newline), or with `continue_after` >= 0 keep the rows
  // of an existing file whose first column (the step) is <= continue_after and append.
  CsvSeries(std::filesystem::path file, const std::string& header, long continue_after = -1);
  ~CsvSeries();
  CsvSeries(const CsvSeries&) = delete;
  CsvSeries& operator=(const CsvSeries&) = delete;

  // Append whole lines (each ending in '\n'). RunError naming the file on failure.
  void append(const std::string& lines);
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

// Shortest text that reads back to the same double ("nan" for NaN).
std::string csv_number(double v);

}  // namespace armando
