// USRBIN unformatted files: Fortran sequential records (int32 length, payload, int32 length).
//   record 1             run header, 116/120/124/128 bytes
//   records 2k, 2k+1     binning k header (86 bytes, or the old 70) and its float32 data
//   ("STATISTICS", int32) then one float32 error record per binning   (usbsuw only)
// Markers and numbers are native-endian; a file written on a big-endian machine is read by
// swapping, told by the first marker.
#include <bit>
#include <cstring>
#include <string>

#include "armando/error.hpp"
#include "armando/fluka/usrbin.hpp"
#include "usrbin_detail.hpp"

namespace armando::fluka {

namespace {

std::uint32_t swap32(std::uint32_t v) {
  return (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24);
}

struct Record {
  std::string_view payload;
  std::size_t offset = 0;  // of the leading marker
};

class RecordReader {
 public:
  RecordReader(std::string_view bytes, const std::string& file, bool swap)
      : bytes_(bytes), file_(file), swap_(swap) {}

  bool at_end() const { return pos_ == bytes_.size(); }
  std::size_t position() const { return pos_; }

  // The next record; `what` names it in messages ("record 3 (binning 1 data)").
  Record next(const std::string& what) {
    const std::size_t start = pos_;
    if (bytes_.size() - pos_ < 4)
      fail(what, start,
           "truncated: " + std::to_string(bytes_.size() - pos_) +
               " bytes left where a 4-byte record marker should be");
    const std::uint32_t n = u32(pos_);
    if (n > bytes_.size() - pos_ - 4)
      fail(what, start,
           "record marker says " + std::to_string(n) + " bytes but only " +
               std::to_string(bytes_.size() - pos_ - 4) +
               " follow: the file is truncated or not a Fortran unformatted file");
    if (bytes_.size() - pos_ - 4 - n < 4)
      fail(what, start,
           "truncated: the trailing record marker (" + std::to_string(n) + " bytes) is missing");
    const std::uint32_t tail = u32(pos_ + 4 + n);
    if (tail != n)
      fail(what, start,
           "record markers disagree: leading " + std::to_string(n) + ", trailing " +
               std::to_string(tail) + " (at byte " + std::to_string(pos_ + 4 + n) +
               "): the file is corrupt or not a Fortran unformatted file");
    Record r{bytes_.substr(pos_ + 4, n), start};
    pos_ += 8 + static_cast<std::size_t>(n);
    return r;
  }

  std::int32_t i32(std::string_view p, std::size_t at) const {
    return static_cast<std::int32_t>(load(p, at));
  }
  float f32(std::string_view p, std::size_t at) const { return std::bit_cast<float>(load(p, at)); }

  [[noreturn]] void fail(const std::string& what, std::size_t offset,
                         const std::string& msg) const {
    throw InputError(file_ + ": " + what + " at byte " + std::to_string(offset) + ": " + msg);
  }

 private:
  std::uint32_t u32(std::size_t at) const { return load(bytes_, at); }
  std::uint32_t load(std::string_view p, std::size_t at) const {
    std::uint32_t v;
    std::memcpy(&v, p.data() + at, 4);
    if constexpr (std::endian::native == std::endian::big) v = swap32(v);
    return swap_ ? swap32(v) : v;
  }

  std::string_view bytes_;
  const std::string& file_;
  bool swap_;
  std::size_t pos_ = 0;
};

bool is_run_header_length(std::uint32_t n) { return n == 116 || n == 120 || n == 124 || n == 128; }

std::string fortran_text(std::string_view s) {
  std::string t(s);
  while (!t.empty() && (t.back() == ' ' || t.back() == '\0')) t.pop_back();
  return t;
}

void read_run_header(const RecordReader& rr, const Record& r, Usrbin& u) {
  const std::string_view p = r.payload;
  u.header_bytes = static_cast<int>(p.size());
  u.title = fortran_text(p.substr(0, 80));
  u.time = fortran_text(p.substr(80, 32));
  long long ncase = 0, mcase = 0;
  if (p.size() == 116) {
    // usbrea reads the last word as NCASE, flair as the weight: an int when plausible.
    const std::int32_t n = rr.i32(p, 112);
    if (n > 0) {
      ncase = n;
      u.weight = static_cast<double>(n);
    } else {
      u.weight = rr.f32(p, 112);
      ncase = 1;
    }
  } else {
    u.weight = rr.f32(p, 112);
    ncase = rr.i32(p, 116);
    if (p.size() == 124) u.batches = rr.i32(p, 120);
    if (p.size() == 128) {
      mcase = rr.i32(p, 120);
      u.batches = rr.i32(p, 124);
    }
  }
  u.primaries = ncase + 1000000000LL * mcase;
  u.form = p.size() == 120 || p.size() == 116 ? Form::binary : Form::merged;
}

Detector read_binning_header(const RecordReader& rr, const Record& r, const std::string& what) {
  const std::string_view p = r.payload;
  Detector d;
  d.number = rr.i32(p, 0);
  d.name = fortran_text(p.substr(4, 10));
  d.type = rr.i32(p, 14);
  d.quantity = rr.i32(p, 18);
  auto axis = [&](std::size_t at, BinAxis& a) {
    a.low = rr.f32(p, at);
    a.high = rr.f32(p, at + 4);
    a.n = rr.i32(p, at + 8);
  };
  axis(22, d.x);
  axis(38, d.y);
  axis(54, d.z);
  d.long_header = p.size() == 86;
  if (d.long_header) {
    d.nonzero_only = rr.i32(p, 70) != 0;
    d.birks1 = rr.f32(p, 74);
    d.birks2 = rr.f32(p, 78);
    d.time_cut = rr.f32(p, 82);
  }
  detail::check_detector_shape(d, [&](const std::string& msg) { rr.fail(what, r.offset, msg); });
  detail::snap_phi(d);
  return d;
}

std::vector<double> read_floats(const RecordReader& rr, const Record& r, std::size_t count,
                                const std::string& what) {
  if (r.payload.size() != 4 * count)
    rr.fail(what, r.offset,
            "holds " + std::to_string(r.payload.size()) + " bytes but the binning's " +
                std::to_string(count) + " bins need " + std::to_string(4 * count) +
                " (4 bytes each): wrong bin count or a corrupt file");
  std::vector<double> v(count);
  for (std::size_t i = 0; i < count; ++i) v[i] = rr.f32(r.payload, 4 * i);
  return v;
}

bool is_statistics(std::string_view p) { return p.size() == 14 && p.substr(0, 10) == "STATISTICS"; }

}  // namespace

bool detail::looks_binary(std::string_view bytes) {
  if (bytes.size() < 4) return false;
  std::uint32_t n;
  std::memcpy(&n, bytes.data(), 4);
  return is_run_header_length(n) || is_run_header_length(swap32(n));
}

Usrbin detail::parse_binary(std::string_view bytes, const std::string& file) {
  std::uint32_t first;
  std::memcpy(&first, bytes.data(), 4);
  if constexpr (std::endian::native == std::endian::big) first = swap32(first);
  const bool swap = !is_run_header_length(first);
  RecordReader rr(bytes, file, swap);
  Usrbin u;
  u.big_endian = swap != (std::endian::native == std::endian::big);
  read_run_header(rr, rr.next("record 1 (run header)"), u);
  int rec = 2;
  bool statistics = false;
  while (!rr.at_end()) {
    const std::string what = "record " + std::to_string(rec) + " (binning " +
                             std::to_string(u.detectors.size() + 1) +
                             (u.detectors.empty() ? " header)" : " header or STATISTICS)");
    const Record h = rr.next(what);
    if (is_statistics(h.payload)) {
      statistics = true;
      ++rec;
      break;
    }
    if (h.payload.size() != 86 && h.payload.size() != 70)
      rr.fail(what, h.offset,
              "a binning header holds 86 bytes (70 in old files), this record " +
                  std::to_string(h.payload.size()));
    Detector d = read_binning_header(rr, h, what);
    const std::string data_what = "record " + std::to_string(rec + 1) + " (binning " +
                                  std::to_string(u.detectors.size() + 1) + " data)";
    if (rr.at_end())
      rr.fail(data_what, rr.position(), "truncated: the file ends before the binning's data");
    d.values = read_floats(rr, rr.next(data_what), d.size(), data_what);
    u.detectors.push_back(std::move(d));
    rec += 2;
  }
  if (u.detectors.empty())
    rr.fail("record 2 (binning 1 header)", rr.position(),
            "truncated: the file holds a run header but no binning");
  if (statistics) {
    u.form = Form::merged;
    for (std::size_t k = 0; k < u.detectors.size(); ++k) {
      const std::string what = "record " + std::to_string(rec) + " (binning " +
                               std::to_string(k + 1) + " errors, after STATISTICS)";
      if (rr.at_end())
        rr.fail(what, rr.position(), "truncated: the file ends before the binning's errors");
      u.detectors[k].errors = read_floats(rr, rr.next(what), u.detectors[k].size(), what);
      ++rec;
    }
    if (!rr.at_end())
      rr.fail("record " + std::to_string(rec), rr.position(),
              "unexpected data after the last error record");
  }
  return u;
}

}  // namespace armando::fluka
