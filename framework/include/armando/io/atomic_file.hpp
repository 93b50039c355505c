// Files that appear complete or not at all.
//
// Every output is written under a temporary name in its final folder
// (".<name>.tmp.<pid>"), flushed to disk (fsync), then renamed over the final name, and the
// folder is synced so the rename itself survives a crash. A run killed at any moment leaves
// earlier files intact; a temporary may be left behind, never a half-written final file.
// Errors (full disk, unwritable folder) are RunErrors naming the file and the system's reason.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace armando {

// The temporary name used for `final_path`: same folder, ".<name>.tmp.<pid>".
std::filesystem::path temporary_path_for(const std::filesystem::path& final_path);
// True for names made by temporary_path_for (any pid), so tools can skip or clean them.
bool is_temporary_name(const std::filesystem::path& p);

// A file written through a file descriptor, committed with commit().
// Destroying it uncommitted removes the temporary.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const void* data, std::size_t bytes);
  void write(std::string_view text) { write(text.data(), text.size()); }
  // fsync, close, rename over the final name, fsync the folder.
  void commit();

  const std::filesystem::path& final_path() const { return final_; }
  const std::filesystem::path& temporary_path() const { return temp_; }

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  int fd_ = -1;
  bool committed_ = false;
};

// For files another library writes by name (HDF5): write to temporary_path(), close the
// file in that library, then commit() (fsync, rename, fsync folder). Destroying it
// uncommitted removes the temporary.
class AtomicReplace {
 public:
  explicit AtomicReplace(std::filesystem::path final_path);
  ~AtomicReplace();
  AtomicReplace(const AtomicReplace&) = delete;
  AtomicReplace& operator=(const AtomicReplace&) = delete;

  void commit();
  const std::filesystem::path& final_path() const { return final_; }
  const std::filesystem::path& temporary_path() const { return temp_; }

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

// Whole text or binary content in one call. A path that names a device or a pipe
// (/dev/stdout) is written in place, not replaced.
void write_file_atomic(const std::filesystem::path& final_path, std::string_view content);

// Why a file of `current` bytes cannot grow by `more` bytes ("the file-size limit of N
// bytes", "the free space of N bytes"), or "" when it can. For files that cannot be made
// atomic piece by piece (one HDF5 file per run): check before growing them.
std::string no_room_to_grow(const std::filesystem::path& file, std::uintmax_t current,
                            std::uintmax_t more);

// The run calls this before starting: creates the folder if needed, then proves it can hold
// a file (creates, syncs and removes a probe). InputError naming the folder otherwise.
void check_writable_dir(const std::filesystem::path& dir);

}  // namespace armando
