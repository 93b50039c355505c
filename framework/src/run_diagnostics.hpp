// The run's diagnostics files (output.statistics, output.probes) as the step loop writes
// them: statistics.csv and probe_<name>.csv in the output folder.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <vector>

#include "armando/io/csv_series.hpp"
#include "armando/kernel.hpp"
#include "armando/output_diagnostics.hpp"
#include "armando/run_statistics.hpp"

namespace armando {

struct DiagnosticsFrame {
  const ParticleSet& ps;
  const std::vector<std::shared_ptr<Term>>& terms;
  const KernelTable& kernel;
  long step = 0;
  double time = 0, dt = 0;
  NeighbourStats neighbours;
};

class RunDiagnostics {
 public:
  // `continue_after` >= 0: a restart at that step continues the folder's files.
  RunDiagnostics(const DiagnosticsChoice& choice, const std::filesystem::path& dir,
                 long continue_after);
  // Write what is due at this step (everything on the final frame).
  void record(const DiagnosticsFrame& f, bool final_frame);

 private:
  DiagnosticsChoice choice_;
  std::unique_ptr<CsvSeries> statistics_;
  std::vector<std::unique_ptr<CsvSeries>> probes_;
  std::chrono::steady_clock::time_point start_;
  long last_step_ = -1;
  double last_wall_ = 0;
  long last_written_ = -1;  // the step of the last row (the final frame may repeat it)
};

}  // namespace armando
