// FLUKA USRBIN binnings: the unformatted file FLUKA writes per run (120-byte run header),
// the file usbsuw writes when it merges runs (128-byte header, then a STATISTICS record and
// the relative errors), and the text form usbrea prints. Layout and the case keys: docs/fluka.md.
//
// Values stay in the file's units (cm, GeV/cm^3 per unit primary weight); the source
// plugins convert to SI with the case's factors. Every malformed file is an InputError
// naming the file, the record and its byte offset (binary) or the line (text).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace armando::fluka {

// One coordinate of a binning: [low, high] in n bins of width (high - low) / n.
struct BinAxis {
  double low = 0, high = 1;
  int n = 1;
  double width() const { return (high - low) / n; }
  double centre(int i) const { return low + (i + 0.5) * width(); }
};

// Mesh kinds the readers interpret (ITUSBN mod 10). Other kinds are read and shown but not
// interpolated.
enum class Mesh { cartesian, cylindrical, other };

struct Detector {
  int number = 1;                 // MB
  std::string name;               // TITUSB, trailing blanks removed
  int type = 0;                   // ITUSBN: 0/10 Cartesian, 1/11 R-Phi-Z (NY = 1: R-Z), ...
  int quantity = 208;             // IDUSBN: 208 ENERGY, 211 EM-ENRGY, 228 DOSE, ...
  BinAxis x, y, z;                // Cartesian x, y, z; cylindrical R [cm], phi [rad], z [cm]
  bool nonzero_only = false;      // LNTZER
  double birks1 = 0, birks2 = 0;  // BKUSBN, B2USBN
  double time_cut = 1e38;         // TCUSBN [s]
  bool long_header = true;        // 86-byte binning header (false: the old 70-byte one)
  std::vector<double> values;     // nx*ny*nz, x (R) fastest, then y (phi), then z
  std::vector<double> errors;     // relative errors (fractions), same shape; empty if none

  Mesh mesh() const;
  std::size_t size() const {
    return static_cast<std::size_t>(x.n) * static_cast<std::size_t>(y.n) *
           static_cast<std::size_t>(z.n);
  }
  std::size_t index(int ix, int iy, int iz) const {
    return static_cast<std::size_t>(ix) +
           static_cast<std::size_t>(x.n) *
               (static_cast<std::size_t>(iy) + static_cast<std::size_t>(y.n) * iz);
  }
  // Volume of bin (ix, iy, iz) [cm^3]: dx dy dz, or (r2^2 - r1^2)/2 dphi dz for R-Phi-Z
  // (an R-Z binning, NY = 1, covers the full turn whatever YLOW/YHIGH say).
  double bin_volume(int ix, int iy, int iz) const;
  // Sum of value * volume over the bins (energy per primary for ENERGY binnings) [GeV].
  double integral() const;
};

enum class Form { binary, merged, text };

struct Usrbin {
  std::string title;        // run title, trailing blanks removed
  std::string time;         // run date and time as FLUKA wrote it
  double weight = 0;        // WEIPRI: total weight of the primaries
  long long primaries = 0;  // NCASE + 1e9 MCASE
  int batches = 1;          // NBATCH (merged files)
  int header_bytes = 120;   // 116, 120, 124 or 128 (binary forms); 0 for text
  bool big_endian = false;  // record markers and numbers were byte-swapped
  Form form = Form::binary;
  std::vector<Detector> detectors;

  // A detector by its number ("2") or its name ("EneDep"); "" picks the only one. An
  // InputError lists the detectors when none matches.
  const Detector& detector(const std::string& choice, const std::string& file) const;
};

// Reads a binary (per-run or merged) or text USRBIN file; the form is told by its first bytes.
Usrbin read_usrbin(const std::filesystem::path& file);
// The same from bytes in memory (`file_name` is used in messages).
Usrbin parse_usrbin(std::string_view bytes, const std::string& file_name);

// Writers (tests, examples, `source/fluka` cases made by the project itself). Binary:
// little-endian, 120-byte run header; `merged` writes usbsuw's 128-byte header and, when
// every detector has errors, the STATISTICS record and the error records. Text: the usbrea
// layout, with the percentage errors when present. Files are written atomically.
void write_usrbin(const std::filesystem::path& file, const Usrbin& u, Form form);
std::string format_usrbin_binary(const Usrbin& u, bool merged);
std::string format_usrbin_text(const Usrbin& u);

}  // namespace armando::fluka
