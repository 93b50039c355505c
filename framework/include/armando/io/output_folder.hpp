// The output folder of a run: one run at a time, and never a mix of two runs' files.
//
// Opening it creates the folder, proves it can hold a file, and takes its lock
// (armando.lock, holding the pid; an flock that the kernel drops when the process dies, so a
// killed run leaves no lock that stops the next). A folder that holds an earlier run's
// outputs (its marker .armando-run, or checkpoints) is refused unless the run continues
// from a checkpoint in that same folder (a restart appends to its series) or `overwrite`
// asks to clear them first. Refusals are InputErrors naming the folder and the way out.
#pragma once

#include <filesystem>
#include <string>

namespace armando {

struct OutputFolderRequest {
  std::filesystem::path dir;
  std::string case_name;          // the writers' file stem
  std::string log_file;           // the log's file name in the folder
  std::filesystem::path restart;  // the checkpoint the run continues from (empty: none)
  bool overwrite = false;         // clear an earlier run's outputs first
};

class OutputFolder {
 public:
  explicit OutputFolder(const OutputFolderRequest& req);
  ~OutputFolder();  // releases the lock
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  // True when the run continues the series already in the folder (a restart into it).
  bool continues() const { return continues_; }
  // The run starts writing: mark the folder as holding its outputs (.armando-run).
  void mark();

 private:
  OutputFolderRequest req_;
  std::filesystem::path dir_;
  std::filesystem::path lock_;
  int lock_fd_ = -1;
  bool continues_ = false;
};

}  // namespace armando
