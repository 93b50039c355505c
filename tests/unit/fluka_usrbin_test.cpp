// USRBIN reader and writer: both binary layouts (per-run 120-byte header; usbsuw's 128-byte
// header with STATISTICS and errors), the usbrea text, Cartesian and R-Phi-Z / R-Z, several
// binnings, byte order; every malformed-file rule with its message; the interpolation.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "armando/error.hpp"
#include "armando/fluka/binned_field.hpp"
#include "armando/fluka/usrbin.hpp"
#include "usrbin_samples.hpp"

namespace {

namespace fs = std::filesystem;
using namespace armando;
using armando::testing::add_errors;
using armando::testing::cartesian_gaussian;
using armando::testing::cylindrical_spot;
using armando::testing::usrbin_run;

fluka::Usrbin two_binnings(bool errors) {
  fluka::Usrbin u = usrbin_run("two binnings");
  u.detectors.push_back(cartesian_gaussian(10, 8, 20));
  u.detectors.push_back(cylindrical_spot(12, 6, 10));
  if (errors)
    for (auto& d : u.detectors) add_errors(d);
  return u;
}

// The message an input error gives (empty when none is thrown).
std::string error_of(std::string_view bytes, const std::string& name = "bad.bnn") {
  try {
    fluka::parse_usrbin(bytes, name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_same_binning(const fluka::Detector& a, const fluka::Detector& b, double rel) {
  EXPECT_EQ(a.number, b.number);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.quantity, b.quantity);
  EXPECT_EQ(a.x.n, b.x.n);
  EXPECT_EQ(a.y.n, b.y.n);
  EXPECT_EQ(a.z.n, b.z.n);
  EXPECT_NEAR(a.x.low, b.x.low, 1e-6);
  EXPECT_NEAR(a.x.high, b.x.high, 1e-6);
  EXPECT_NEAR(a.y.low, b.y.low, 1e-4);
  EXPECT_NEAR(a.z.high, b.z.high, 1e-6);
  ASSERT_EQ(a.values.size(), b.values.size());
  for (std::size_t k = 0; k < a.values.size(); ++k)
    ASSERT_NEAR(a.values[k], b.values[k], rel * std::abs(a.values[k]) + 1e-30) << "bin " << k;
  ASSERT_EQ(a.errors.size(), b.errors.size());
  for (std::size_t k = 0; k < a.errors.size(); ++k)
    ASSERT_NEAR(a.errors[k], b.errors[k], rel * a.errors[k]) << "error " << k;
}

TEST(UsrbinBinary, PerRunLayoutRoundTrip) {
  const fluka::Usrbin u = two_binnings(false);
  const std::string bytes = fluka::format_usrbin_binary(u, false);
  // 4+120+4, then per binning 4+86+4 and 4+4N+4.
  EXPECT_EQ(bytes.size(), 128u + 94 + (8 + 4 * 1600) + 94 + (8 + 4 * 720));
  const fluka::Usrbin r = fluka::parse_usrbin(bytes, "run.bnn");
  EXPECT_EQ(r.form, fluka::Form::binary);
  EXPECT_EQ(r.header_bytes, 120);
  EXPECT_EQ(r.title, "two binnings");
  EXPECT_EQ(r.time, u.time);
  EXPECT_EQ(r.primaries, 1000);
  EXPECT_DOUBLE_EQ(r.weight, 1000.0);
  ASSERT_EQ(r.detectors.size(), 2u);
  expect_same_binning(u.detectors[0], r.detectors[0], 1e-7);  // float32 storage
  expect_same_binning(u.detectors[1], r.detectors[1], 1e-7);
  EXPECT_TRUE(r.detectors[0].errors.empty());
  EXPECT_EQ(r.detectors[1].mesh(), fluka::Mesh::cylindrical);
}

TEST(UsrbinBinary, MergedLayoutKeepsStatisticsAndErrors) {
  fluka::Usrbin u = two_binnings(true);
  u.primaries = 3000000000LL + 17;  // NCASE + 1e9 MCASE
  u.batches = 7;
  const std::string bytes = fluka::format_usrbin_binary(u, true);
  EXPECT_EQ(bytes.size(),
            136u + 94 + (8 + 4 * 1600) + 94 + (8 + 4 * 720) + 22 + (8 + 4 * 1600) + (8 + 4 * 720));
  EXPECT_NE(bytes.find("STATISTICS"), std::string::npos);
  const fluka::Usrbin r = fluka::parse_usrbin(bytes, "merged.bnn");
  EXPECT_EQ(r.form, fluka::Form::merged);
  EXPECT_EQ(r.header_bytes, 128);
  EXPECT_EQ(r.primaries, 3000000017LL);
  EXPECT_EQ(r.batches, 7);
  ASSERT_EQ(r.detectors.size(), 2u);
  expect_same_binning(u.detectors[0], r.detectors[0], 1e-7);
  expect_same_binning(u.detectors[1], r.detectors[1], 1e-7);
}

TEST(UsrbinBinary, BigEndianFileIsReadBySwapping) {
  const fluka::Usrbin u = two_binnings(true);
  std::string bytes = fluka::format_usrbin_binary(u, true);
  // Every 4-byte word of this file is a marker, int32 or float32, except the texts.
  std::string swapped = bytes;
  auto swap_word = [&](std::size_t at) {
    std::swap(swapped[at], swapped[at + 3]);
    std::swap(swapped[at + 1], swapped[at + 2]);
  };
  std::size_t pos = 0;
  int rec = 0;
  while (pos < bytes.size()) {
    const std::uint32_t n = static_cast<unsigned char>(bytes[pos]) |
                            static_cast<unsigned char>(bytes[pos + 1]) << 8 |
                            static_cast<unsigned char>(bytes[pos + 2]) << 16 |
                            static_cast<unsigned char>(bytes[pos + 3]) << 24;
    swap_word(pos);
    swap_word(pos + 4 + n);
    const std::size_t p = pos + 4;
    std::vector<std::size_t> words;
    if (rec == 0) {
      for (std::size_t k = 112; k < n; k += 4) words.push_back(k);
    } else if (n == 86) {
      words.push_back(0);
      for (std::size_t k = 14; k < n; k += 4) words.push_back(k);
    } else if (n == 14) {
      words.push_back(10);
    } else {
      for (std::size_t k = 0; k < n; k += 4) words.push_back(k);
    }
    for (auto k : words) swap_word(p + k);
    pos += 8 + n;
    ++rec;
  }
  const fluka::Usrbin r = fluka::parse_usrbin(swapped, "big.bnn");
  EXPECT_TRUE(r.big_endian);
  ASSERT_EQ(r.detectors.size(), 2u);
  expect_same_binning(u.detectors[0], r.detectors[0], 1e-7);
  expect_same_binning(u.detectors[1], r.detectors[1], 1e-7);
}

TEST(UsrbinText, RoundTripBothGeometriesWithErrors) {
  fluka::Usrbin u = two_binnings(true);
  fluka::Detector rz = cylindrical_spot(8, 1, 5, 3, "RZ");
  rz.type = 1;
  rz.y = {0.5, -0.25, 1};  // R-Z: the phi slots hold the axis position
  u.detectors.push_back(rz);
  const std::string text = fluka::format_usrbin_text(u);
  EXPECT_NE(text.find("   Cartesian binning n.   1  \"EneDep    \" , generalized particle n.  208"),
            std::string::npos);
  EXPECT_NE(text.find("   R-Phi-Z   binning n.   2"), std::string::npos);
  EXPECT_NE(text.find("   R - Z     binning n.   3"), std::string::npos);
  EXPECT_NE(text.find("      P coordinate: from -3.1416E+00 to  3.1416E+00 rad,     6 bins"),
            std::string::npos);
  EXPECT_NE(text.find("Total number of particles followed           1000, for a total weight of  "
                      "1.0000E+03"),
            std::string::npos);
  const fluka::Usrbin r = fluka::parse_usrbin(text, "run.lis");
  EXPECT_EQ(r.form, fluka::Form::text);
  EXPECT_EQ(r.title, "two binnings");
  EXPECT_EQ(r.time, u.time);
  EXPECT_EQ(r.primaries, 1000);
  ASSERT_EQ(r.detectors.size(), 3u);
  expect_same_binning(u.detectors[0], r.detectors[0], 6e-5);  // E11.4: 5 digits
  expect_same_binning(u.detectors[1], r.detectors[1], 6e-5);
  expect_same_binning(u.detectors[2], r.detectors[2], 6e-5);
  EXPECT_EQ(r.detectors[2].y.n, 1);
}

TEST(UsrbinText, ExponentWithoutE) {
  // usbrea's E11.4 drops the E for three-digit exponents.
  fluka::Usrbin u = usrbin_run("tiny");
  fluka::Detector d = cartesian_gaussian(2, 1, 1);
  u.detectors.push_back(d);
  std::string text = fluka::format_usrbin_text(u);
  const auto at = text.rfind("\n     ") + 6;
  text.replace(at, text.size() - at, " 1.2345-100  2.5000E-03\n");
  const fluka::Usrbin r = fluka::parse_usrbin(text, "tiny.lis");
  EXPECT_DOUBLE_EQ(r.detectors[0].values[0], 1.2345e-100);
  EXPECT_DOUBLE_EQ(r.detectors[0].values[1], 2.5e-3);
}

TEST(UsrbinFile, WriteReadAndChooseDetector) {
  const fs::path dir = fs::temp_directory_path() / ("armando_usrbin_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fluka::Usrbin u = two_binnings(true);
  for (auto form : {fluka::Form::binary, fluka::Form::merged, fluka::Form::text}) {
    const fs::path f = dir / ("f" + std::to_string(static_cast<int>(form)));
    fluka::write_usrbin(f, u, form);
    const fluka::Usrbin r = fluka::read_usrbin(f);
    EXPECT_EQ(r.form, form);
    EXPECT_EQ(r.detector("2", f.string()).name, "Spot");
    EXPECT_EQ(r.detector("EneDep", f.string()).number, 1);
    try {
      r.detector("Dose", f.string());
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("no binning numbered or named 'Dose'; binnings: 1 "
                                           "\"EneDep\", 2 \"Spot\""),
                std::string::npos)
          << e.what();
    }
    try {
      r.detector("", f.string());
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("holds 2 binnings: choose one"), std::string::npos);
    }
  }
  fs::remove_all(dir);
}

// ---- malformed files: each rule names the file, the record and the byte offset ----

TEST(UsrbinMalformed, EmptyAndForeignFiles) {
  EXPECT_EQ(error_of(""), "bad.bnn: empty file: not a USRBIN binning");
  EXPECT_NE(error_of("hello world\nthis is text\n")
                .find("bad.bnn: not a USRBIN file: neither a "
                      "Fortran unformatted binning"),
            std::string::npos);
  std::string junk(300, '\x07');
  EXPECT_NE(error_of(junk).find("not a USRBIN file"), std::string::npos);
}

TEST(UsrbinMalformed, TruncatedAtEveryRecord) {
  const fluka::Usrbin u = two_binnings(true);
  const std::string bytes = fluka::format_usrbin_binary(u, true);
  // Record starts: run header 0; binning 1 header 136, data 230; binning 2 header 6638,
  // data 6732; STATISTICS 9620; errors 9642, 16050; end 18938.
  struct Cut {
    std::size_t at;
    const char* expect;
  };
  const Cut cuts[] = {
      {2,
       "bad.bnn: not a USRBIN file: neither a Fortran unformatted binning"},  // too short to tell
      {60, "bad.bnn: record 1 (run header) at byte 0: record marker says 128 bytes but only 56"},
      {132, "bad.bnn: record 1 (run header) at byte 0: truncated: the trailing record marker"},
      {136,
       "bad.bnn: record 2 (binning 1 header) at byte 136: truncated: the file holds a run "
       "header but no binning"},
      {150, "bad.bnn: record 2 (binning 1 header) at byte 136: record marker says 86 bytes"},
      {230,
       "bad.bnn: record 3 (binning 1 data) at byte 230: truncated: the file ends before the "
       "binning's data"},
      {5000, "bad.bnn: record 3 (binning 1 data) at byte 230: record marker says 6400 bytes"},
      {6700,
       "bad.bnn: record 4 (binning 2 header or STATISTICS) at byte 6638: record marker says 86 "
       "bytes"},
      {9000, "bad.bnn: record 5 (binning 2 data) at byte 6732: record marker says 2880"},
      {9630,
       "bad.bnn: record 6 (binning 3 header or STATISTICS) at byte 9620: record marker says 14 "
       "bytes"},
      {9642,
       "bad.bnn: record 7 (binning 1 errors, after STATISTICS) at byte 9642: truncated: the "
       "file ends before the binning's errors"},
      {12000,
       "bad.bnn: record 7 (binning 1 errors, after STATISTICS) at byte 9642: record "
       "marker says 6400"},
      {bytes.size() - 2,
       "bad.bnn: record 8 (binning 2 errors, after STATISTICS) at byte 16050: "
       "truncated: the trailing record marker (2880 bytes) is missing"},
  };
  for (const auto& c : cuts) {
    const std::string msg = error_of(std::string_view(bytes).substr(0, c.at));
    EXPECT_EQ(msg.rfind(c.expect, 0), 0u) << "cut at " << c.at << ": " << msg;
  }
  EXPECT_EQ(error_of(bytes), "");
}

TEST(UsrbinMalformed, WrongMarkerWrongSizesWrongCounts) {
  const fluka::Usrbin u = two_binnings(false);
  const std::string good = fluka::format_usrbin_binary(u, false);
  {
    std::string b = good;
    b[222 + 4 + 6400] ^= 0x01;  // trailing marker of binning 1's data
    EXPECT_EQ(error_of(b).rfind("bad.bnn: record 3 (binning 1 data) at byte 222: record markers "
                                "disagree: leading 6400, trailing 6401 (at byte 6626)",
                                0),
              0u)
        << error_of(b);
  }
  {
    // A binning header that claims more bins than its data record holds.
    std::string b = good;
    b[128 + 4 + 30] = 11;  // NXBIN 10 -> 11
    EXPECT_EQ(error_of(b).rfind("bad.bnn: record 3 (binning 1 data) at byte 222: holds 6400 "
                                "bytes but the binning's 1760 bins need 7040 (4 bytes each): "
                                "wrong bin count",
                                0),
              0u)
        << error_of(b);
  }
  {
    std::string b = good;
    b[128 + 4 + 30] = 0;  // NXBIN 0
    EXPECT_NE(error_of(b).find("record 2 (binning 1 header) at byte 128: binning 1 has 0 x bins"),
              std::string::npos)
        << error_of(b);
  }
  {
    // A binning header record of the wrong length: cut 4 bytes out of it, markers fixed.
    std::string b = good.substr(0, 128) + std::string("\x52\0\0\0", 4) + good.substr(132, 82) +
                    std::string("\x52\0\0\0", 4) + good.substr(222);
    EXPECT_EQ(error_of(b).rfind("bad.bnn: record 2 (binning 1 header) at byte 128: a binning "
                                "header holds 86 bytes (70 in old files), this record 82",
                                0),
              0u)
        << error_of(b);
  }
  {
    // Extra bytes after the last error record.
    const std::string merged = fluka::format_usrbin_binary(two_binnings(true), true) + "xxxxxxxx";
    EXPECT_NE(error_of(merged).find("record 9 at byte"), std::string::npos) << error_of(merged);
  }
}

TEST(UsrbinMalformed, TextRules) {
  fluka::Usrbin u = usrbin_run("t");
  u.detectors.push_back(cartesian_gaussian(4, 3, 2));
  add_errors(u.detectors[0]);
  const std::string text = fluka::format_usrbin_text(u);
  // Truncated inside the values.
  const auto data = text.find("accurate deposition");
  const std::string cut = text.substr(0, text.find('\n', data + 60));
  EXPECT_NE(error_of(cut, "t.lis")
                .find("truncated: the file ends after 10 of the 24 values of "
                      "binning 1"),
            std::string::npos)
      << error_of(cut, "t.lis");
  // A header claiming fewer bins than the values given.
  std::string fewer = text;
  fewer.replace(fewer.find("    4 bins"), 10, "    3 bins");
  EXPECT_NE(error_of(fewer, "t.lis").find("more values than binning 1's 18 bins: wrong bin count"),
            std::string::npos)
      << error_of(fewer, "t.lis");
  // A bad number names its line.
  std::string bad = text;
  bad.replace(bad.find("E-", bad.find("E-", data) + 2), 2, "Q-");  // the line's 2nd value
  const std::string m = error_of(bad, "t.lis");
  EXPECT_NE(m.find("t.lis:16: values: '"), std::string::npos) << m;
  EXPECT_NE(m.find("is not a number"), std::string::npos) << m;
  // Truncated before the data banner.
  const std::string head = text.substr(0, text.find("      Data follow"));
  EXPECT_NE(error_of(head, "t.lis").find("has no 'Data follow in a matrix' line"),
            std::string::npos);
  // Truncated inside the errors.
  const std::string errs = text.substr(0, text.size() - 30);
  EXPECT_NE(error_of(errs, "t.lis").find("of the 24 percentage errors of binning 1"),
            std::string::npos)
      << error_of(errs, "t.lis");
}

// ---- geometry and interpolation ----

TEST(UsrbinGeometry, VolumesAndIntegral) {
  const fluka::Detector c = cartesian_gaussian(10, 8, 20);
  EXPECT_NEAR(c.bin_volume(3, 2, 1), 0.4 * 0.5 * 0.4, 1e-15);
  const fluka::Detector r = cylindrical_spot(4, 6, 2);
  // Ring 2: r from 1.0 to 1.5 cm, dphi = 2 pi / 6, dz = 4 cm.
  EXPECT_NEAR(r.bin_volume(2, 0, 0), 0.5 * (1.5 * 1.5 - 1.0) * (2 * std::numbers::pi / 6) * 4.0,
              1e-12);
  double vol = 0;
  for (int iz = 0; iz < 2; ++iz)
    for (int ip = 0; ip < 6; ++ip)
      for (int ir = 0; ir < 4; ++ir) vol += r.bin_volume(ir, ip, iz);
  EXPECT_NEAR(vol, std::numbers::pi * 4.0 * 8.0, 1e-9);  // the whole cylinder
  fluka::Detector ones = r;
  std::fill(ones.values.begin(), ones.values.end(), 1.0);
  EXPECT_NEAR(ones.integral(), std::numbers::pi * 4.0 * 8.0, 1e-9);
}

TEST(UsrbinField, CartesianTrilinearIsExactForLinearFields) {
  fluka::Detector d = cartesian_gaussian(5, 4, 6);
  auto lin = [](double x, double y, double z) { return 1.0 + 0.5 * x - 0.25 * y + 0.125 * z; };
  for (int iz = 0; iz < 6; ++iz)
    for (int iy = 0; iy < 4; ++iy)
      for (int ix = 0; ix < 5; ++ix)
        d.values[d.index(ix, iy, iz)] = lin(d.x.centre(ix), d.y.centre(iy), d.z.centre(iz));
  const fluka::BinnedField f(d, "lin");
  // Inside the hull of the centres: exact.
  for (double x : {-1.5, -0.3, 0.9, 1.59})
    for (double y : {-1.4, 0.2, 1.49})
      for (double z : {0.7, 3.3, 7.3}) EXPECT_NEAR(f.interpolate(x, y, z), lin(x, y, z), 1e-12);
  // Between the last centre and the edge: clamped to the edge value.
  EXPECT_NEAR(f.interpolate(1.95, 0.2, 3.3), lin(1.6, 0.2, 3.3), 1e-12);
  // Outside: zero, or clamped.
  EXPECT_EQ(f.interpolate(2.01, 0.2, 3.3), 0.0);
  EXPECT_NEAR(f.interpolate(2.5, 0.2, 3.3, true), lin(1.6, 0.2, 3.3), 1e-12);
  EXPECT_EQ(f.binned(2.01, 0.0, 1.0), 0.0);
  EXPECT_EQ(f.bin_of(-2.0, -2.0, 0.0), (std::array<int, 3>{0, 0, 0}));
  EXPECT_EQ(f.bin_of(2.0, 2.0, 8.0), (std::array<int, 3>{4, 3, 5}));
}

TEST(UsrbinField, CylindricalPhiPeriodicAndAxis) {
  fluka::Detector d = cylindrical_spot(10, 8, 8);
  // Make the field linear in r and in cos/sin-free phi steps: v = r * (1 + iphi).
  for (int iz = 0; iz < 8; ++iz)
    for (int ip = 0; ip < 8; ++ip)
      for (int ir = 0; ir < 10; ++ir) d.values[d.index(ir, ip, iz)] = d.x.centre(ir) * (1 + ip);
  const fluka::BinnedField f(d, "cyl");
  const double dphi = 2 * std::numbers::pi / 8;
  auto at = [&](double r, double phi, double z) {
    return f.interpolate(r * std::cos(phi), r * std::sin(phi), z);
  };
  // At a bin centre the bin's value.
  EXPECT_NEAR(at(d.x.centre(3), -std::numbers::pi + 2.5 * dphi, 3.0), d.x.centre(3) * 3, 1e-12);
  // Across phi = pi (between the last bin and the first): periodic, halfway between them.
  EXPECT_NEAR(at(d.x.centre(3), std::numbers::pi, 3.0), d.x.centre(3) * 0.5 * (8 + 1), 1e-9);
  EXPECT_NEAR(at(d.x.centre(3), -std::numbers::pi + 1e-12, 3.0), d.x.centre(3) * 4.5, 1e-9);
  // Linear in r between ring centres.
  const double phi2 = -std::numbers::pi + 4.5 * dphi;
  EXPECT_NEAR(at(0.95, phi2, 3.0), 0.95 * 5, 1e-12);
  // Near the axis: one value at r = 0 whatever the azimuth, the phi-average of ring 0.
  const double axis = d.x.centre(0) * (1 + 2 + 3 + 4 + 5 + 6 + 7 + 8) / 8.0;
  EXPECT_NEAR(f.interpolate(0.0, 0.0, 3.0), axis, 1e-12);
  for (double phi : {0.1, 1.0, 2.5, -2.0}) EXPECT_NEAR(at(1e-9, phi, 3.0), axis, 1e-8);
  // Halfway to the first ring centre: halfway between the axis and the ring.
  EXPECT_NEAR(at(0.5 * d.x.centre(0), phi2, 3.0), 0.5 * (axis + d.x.centre(0) * 5), 1e-12);
  // Outside R or z: zero.
  EXPECT_EQ(at(2.1, 0.3, 3.0), 0.0);
  EXPECT_EQ(at(1.0, 0.3, 8.5), 0.0);
  // A binning from 0 to 2 pi reads the same azimuths.
  fluka::Detector d2 = d;
  d2.y = {0.0, 2 * std::numbers::pi, 8};
  const fluka::BinnedField f2(d2, "cyl2");
  // Across phi = 0, its seam: halfway between the last bin (8) and the first (1).
  EXPECT_NEAR(f2.interpolate(1.0, -1e-9, 3.0), 1.0 * 4.5, 1e-6);
  EXPECT_NEAR(f2.interpolate(1.0, 1e-9, 3.0), 1.0 * 4.5, 1e-6);
}

TEST(UsrbinField, OtherBinningTypesAreRefused) {
  fluka::Detector d = cartesian_gaussian(2, 2, 2);
  d.type = 2;  // by region
  try {
    fluka::BinnedField f(d, "reg.bnn");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reg.bnn: binning 1 \"EneDep\" has type 2, which is not "
                                         "interpolated"),
              std::string::npos);
  }
}

}  // namespace
