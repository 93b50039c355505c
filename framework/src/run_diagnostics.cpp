#include "run_diagnostics.hpp"

#include "armando/probes.hpp"

namespace armando {

RunDiagnostics::RunDiagnostics(const DiagnosticsChoice& choice, const std::filesystem::path& dir,
                               long continue_after)
    : choice_(choice), start_(std::chrono::steady_clock::now()) {
  if (choice_.statistics_every > 0)
    statistics_ =
        std::make_unique<CsvSeries>(dir / "statistics.csv", statistics_header(), continue_after);
  for (const auto& p : choice_.probes)
    probes_.push_back(std::make_unique<CsvSeries>(dir / ("probe_" + p.name + ".csv"),
                                                  probe_header(), continue_after));
  last_written_ = continue_after;
}

void RunDiagnostics::record(const DiagnosticsFrame& f, bool final_frame) {
  // A restart's first frame is the row its checkpoint's run already wrote.
  if (f.step == last_written_) return;
  bool wrote = false;
  if (statistics_ && (f.step % choice_.statistics_every == 0 || final_frame)) {
    StatisticsRow r = statistics_of(f.ps, f.terms);
    r.step = f.step;
    r.time = f.time;
    r.dt = f.dt;
    r.neighbours = f.neighbours;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (last_step_ >= 0 && r.wall_s > last_wall_)
      r.particle_steps_per_s = static_cast<double>(f.ps.n_real) *
                               static_cast<double>(f.step - last_step_) / (r.wall_s - last_wall_);
    last_step_ = f.step;
    last_wall_ = r.wall_s;
    statistics_->append(statistics_line(r));
    wrote = true;
  }
  for (std::size_t k = 0; k < probes_.size(); ++k) {
    const ProbeChoice& p = choice_.probes[k];
    if (f.step % p.every != 0 && !final_frame) continue;
    const std::vector<ProbeSample> s = sample_probes(f.ps, f.kernel, p.points);
    std::string lines;
    for (std::size_t i = 0; i < s.size(); ++i)
      lines += probe_line(f.step, f.time, i, p.points[i], s[i]);
    probes_[k]->append(lines);
    wrote = true;
  }
  if (wrote) last_written_ = f.step;
}

}  // namespace armando
