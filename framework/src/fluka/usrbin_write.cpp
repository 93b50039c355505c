// USRBIN writers: the unformatted layouts FLUKA (per run) and usbsuw (merged) write, and the
// usbrea text. Used by the tests and by cases that make their own binnings.
#include <bit>
#include <cstring>

#include "armando/error.hpp"
#include "armando/fluka/usrbin.hpp"
#include "armando/io/atomic_file.hpp"

namespace armando::fluka {

namespace {

class RecordWriter {
 public:
  void begin() {
    start_ = out_.size();
    put_u32(0);
  }
  void end() {
    const auto n = static_cast<std::uint32_t>(out_.size() - start_ - 4);
    for (int k = 0; k < 4; ++k) out_[start_ + k] = static_cast<char>((n >> (8 * k)) & 0xff);
    put_u32(n);
  }
  void put_u32(std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out_.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
  }
  void i32(long long v) { put_u32(static_cast<std::uint32_t>(static_cast<std::int32_t>(v))); }
  void f32(double v) { put_u32(std::bit_cast<std::uint32_t>(static_cast<float>(v))); }
  void text(const std::string& s, std::size_t n) {
    std::string t = s.substr(0, n);
    t.resize(n, ' ');
    out_ += t;
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
  std::size_t start_ = 0;
};

}  // namespace

std::string format_usrbin_binary(const Usrbin& u, bool merged) {
  RecordWriter w;
  w.begin();
  w.text(u.title, 80);
  w.text(u.time, 32);
  w.f32(u.weight);
  w.i32(u.primaries % 1000000000LL);
  if (merged) {
    w.i32(u.primaries / 1000000000LL);
    w.i32(u.batches);
  }
  w.end();
  bool all_errors = merged && !u.detectors.empty();
  for (const auto& d : u.detectors) {
    if (d.values.size() != d.size())
      throw InputError("USRBIN writer: binning " + std::to_string(d.number) + " has " +
                       std::to_string(d.values.size()) + " values for " + std::to_string(d.size()) +
                       " bins");
    all_errors = all_errors && d.errors.size() == d.size();
    w.begin();
    w.i32(d.number);
    w.text(d.name, 10);
    w.i32(d.type);
    w.i32(d.quantity);
    for (const BinAxis* a : {&d.x, &d.y, &d.z}) {
      w.f32(a->low);
      w.f32(a->high);
      w.i32(a->n);
      w.f32(a->width());
    }
    w.i32(d.nonzero_only ? 1 : 0);
    w.f32(d.birks1);
    w.f32(d.birks2);
    w.f32(d.time_cut);
    w.end();
    w.begin();
    for (double v : d.values) w.f32(v);
    w.end();
  }
  if (all_errors) {
    w.begin();
    w.text("STATISTICS", 10);
    w.i32(1);
    w.end();
    for (const auto& d : u.detectors) {
      w.begin();
      for (double v : d.errors) w.f32(v);
      w.end();
    }
  }
  return w.take();
}

void write_usrbin(const std::filesystem::path& file, const Usrbin& u, Form form) {
  write_file_atomic(file, form == Form::text ? format_usrbin_text(u)
                                             : format_usrbin_binary(u, form == Form::merged));
}

}  // namespace armando::fluka
