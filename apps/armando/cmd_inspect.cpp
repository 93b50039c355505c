// armando inspect fluka FILE [--detector N|NAME] [--at X,Y,Z] [--json]
//
// What a USRBIN file holds, so a user can trust it before running: the run header, each
// binning's geometry, minimum / maximum and where, the volume integral, the errors when
// present, and with --at the value at a point in the file's own units (cm): as binned and
// trilinear between bin centres (clamped at the edges).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "armando/error.hpp"
#include "armando/fluka/binned_field.hpp"
#include "armando/fluka/usrbin.hpp"
#include "cli.hpp"
#include "commands.hpp"

namespace armando::app {

namespace {

void print_usage() {
  std::printf(
      "usage: armando inspect fluka FILE [--detector N|NAME] [--at X,Y,Z] [--json]\n"
      "Show a FLUKA USRBIN binning (FLUKA's unformatted output, usbsuw's merged file or\n"
      "usbrea's text): header, bin geometry, minimum / maximum and where, volume integral,\n"
      "errors when present.\n"
      "  --detector N|NAME  the binning, by number or name (default: every binning)\n"
      "  --at X,Y,Z         the value at a point in the file's units (cm): as binned, and\n"
      "                     trilinear between bin centres clamped at the edges\n"
      "  --json             JSON on stdout: {\"value\", \"header\", \"max\", \"integral\", ...}\n");
}

std::vector<double> point(const std::string& text) {
  std::vector<double> v;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    double x = 0;
    const char* b = text.data() + pos;
    const char* e = text.data() + comma;
    const auto [p, ec] = std::from_chars(b, e, x);
    if (ec != std::errc() || p != e || !std::isfinite(x))
      throw InputError("--at needs X,Y,Z in cm, got '" + text + "'");
    v.push_back(x);
    pos = comma + 1;
  }
  if (v.size() != 3)
    throw InputError("--at needs three coordinates X,Y,Z in cm, got '" + text + "'");
  return v;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

const char* form_name(fluka::Form f) {
  return f == fluka::Form::binary ? "binary" : f == fluka::Form::merged ? "merged" : "text";
}

const char* mesh_name(const fluka::Detector& d) {
  switch (d.mesh()) {
    case fluka::Mesh::cartesian:
      return "Cartesian";
    case fluka::Mesh::cylindrical:
      return d.y.n == 1 ? "R-Z" : "R-Phi-Z";
    default:
      return "other";
  }
}

struct Extremes {
  double min = INFINITY, max = -INFINITY;
  int at_min[3] = {0, 0, 0}, at_max[3] = {0, 0, 0};
  double err_min = INFINITY, err_max = -INFINITY, err_at_max_value = NAN;
};

Extremes extremes(const fluka::Detector& d) {
  Extremes x;
  for (int iz = 0; iz < d.z.n; ++iz)
    for (int iy = 0; iy < d.y.n; ++iy)
      for (int ix = 0; ix < d.x.n; ++ix) {
        const double v = d.values[d.index(ix, iy, iz)];
        if (v < x.min) x.min = v, x.at_min[0] = ix, x.at_min[1] = iy, x.at_min[2] = iz;
        if (v > x.max) x.max = v, x.at_max[0] = ix, x.at_max[1] = iy, x.at_max[2] = iz;
      }
  if (!d.errors.empty()) {
    for (double e : d.errors)
      x.err_min = std::min(x.err_min, e), x.err_max = std::max(x.err_max, e);
    x.err_at_max_value = d.errors[d.index(x.at_max[0], x.at_max[1], x.at_max[2])];
  }
  return x;
}

std::string axis_json(const fluka::BinAxis& a) {
  return "{\"low\": " + num(a.low) + ", \"high\": " + num(a.high) +
         ", \"bins\": " + std::to_string(a.n) + ", \"width\": " + num(a.width()) + "}";
}

std::string where_json(const fluka::Detector& d, const int* b) {
  std::string centre;
  if (d.mesh() != fluka::Mesh::other) {
    const auto c = fluka::BinnedField(d, "").centre_xyz(b[0], b[1], b[2]);
    centre = ", \"centre_cm\": [" + num(c[0]) + ", " + num(c[1]) + ", " + num(c[2]) + "]";
  }
  return "\"bin\": [" + std::to_string(b[0] + 1) + ", " + std::to_string(b[1] + 1) + ", " +
         std::to_string(b[2] + 1) + "]" + centre;
}

struct Probe {
  double binned = 0, trilinear = 0;
  bool inside = false;
};

int inspect_fluka(const std::string& file, const std::string& choice, const std::string& at,
                  bool json) {
  const fluka::Usrbin u = fluka::read_usrbin(file);
  std::vector<const fluka::Detector*> chosen;
  if (!choice.empty() || !at.empty())
    chosen.push_back(&u.detector(choice, file));
  else
    for (const auto& d : u.detectors) chosen.push_back(&d);
  std::vector<double> p;
  Probe probe;
  if (!at.empty()) {
    p = point(at);
    const fluka::BinnedField f(*chosen.front(), file);
    probe.binned = f.binned(p[0], p[1], p[2]);
    probe.trilinear = f.interpolate(p[0], p[1], p[2], true);
    probe.inside = f.inside(p[0], p[1], p[2]);
  }

  std::ostringstream o;
  if (json) {
    o << "{\n";
    if (!at.empty())
      o << "  \"value\": {\"at_cm\": [" << num(p[0]) << ", " << num(p[1]) << ", " << num(p[2])
        << "], \"inside\": " << (probe.inside ? "true" : "false")
        << ", \"binned\": " << num(probe.binned) << ", \"trilinear\": " << num(probe.trilinear)
        << "},\n";
    o << "  \"header\": {\"file\": " << json_string(file) << ", \"form\": \"" << form_name(u.form)
      << "\", \"title\": " << json_string(u.title) << ", \"time\": " << json_string(u.time)
      << ", \"weight\": " << num(u.weight) << ", \"primaries\": " << u.primaries
      << ", \"batches\": " << u.batches << ", \"header_bytes\": " << u.header_bytes
      << ", \"big_endian\": " << (u.big_endian ? "true" : "false") << "},\n";
    o << "  \"binnings\": [\n";
    for (std::size_t k = 0; k < chosen.size(); ++k) {
      const fluka::Detector& d = *chosen[k];
      const Extremes x = extremes(d);
      o << "    {\"number\": " << d.number << ", \"name\": " << json_string(d.name)
        << ", \"type\": " << d.type << ", \"mesh\": \"" << mesh_name(d)
        << "\", \"quantity\": " << d.quantity << ", \"x\": " << axis_json(d.x)
        << ", \"y\": " << axis_json(d.y) << ", \"z\": " << axis_json(d.z)
        << ", \"min\": {\"value\": " << num(x.min) << ", " << where_json(d, x.at_min)
        << "}, \"max\": {\"value\": " << num(x.max) << ", " << where_json(d, x.at_max)
        << "}, \"integral\": " << num(d.integral());
      if (!d.errors.empty())
        o << ", \"errors\": {\"min\": " << num(x.err_min) << ", \"max\": " << num(x.err_max)
          << ", \"at_max\": " << num(x.err_at_max_value) << "}";
      o << "}" << (k + 1 < chosen.size() ? "," : "") << "\n";
    }
    o << "  ]";
    // The chosen (or first) binning's figures at top level, for scripts.
    const fluka::Detector& d0 = *chosen.front();
    o << ",\n  \"max\": " << num(extremes(d0).max) << ",\n  \"integral\": " << num(d0.integral())
      << "\n}\n";
  } else {
    o << file << ": USRBIN, " << form_name(u.form) << " form";
    if (u.header_bytes)
      o << " (" << u.header_bytes << "-byte run header" << (u.big_endian ? ", big-endian" : "")
        << ")";
    o << "\n  title      " << u.title << "\n  time       " << u.time << "\n  primaries  "
      << u.primaries << ", total weight " << num(u.weight);
    if (u.form != fluka::Form::binary) o << ", " << u.batches << " batches";
    o << "\n  binnings   " << u.detectors.size() << "\n";
    for (const auto* dp : chosen) {
      const fluka::Detector& d = *dp;
      const Extremes x = extremes(d);
      const bool cyl = d.mesh() == fluka::Mesh::cylindrical;
      o << "\nbinning " << d.number << " \"" << d.name << "\": " << mesh_name(d) << " (type "
        << d.type << "), generalized particle " << d.quantity
        << (d.quantity == 208 || d.quantity == 211 ? " (energy density, GeV/cm^3 per primary)" : "")
        << "\n";
      auto axis = [&](const char* name, const fluka::BinAxis& a, const char* unit) {
        o << "  " << name << " from " << num(a.low) << " to " << num(a.high) << " " << unit << ", "
          << a.n << " bins of " << num(a.width()) << " " << unit << "\n";
      };
      axis(cyl ? "R  " : "x  ", d.x, "cm");
      if (!(cyl && d.y.n == 1)) axis(cyl ? "phi" : "y  ", d.y, cyl ? "rad" : "cm");
      axis("z  ", d.z, "cm");
      o << "  min " << num(x.min) << " at bin (" << x.at_min[0] + 1 << ", " << x.at_min[1] + 1
        << ", " << x.at_min[2] + 1 << ")\n  max " << num(x.max) << " at bin (" << x.at_max[0] + 1
        << ", " << x.at_max[1] + 1 << ", " << x.at_max[2] + 1 << ")";
      if (d.mesh() != fluka::Mesh::other) {
        const auto c =
            fluka::BinnedField(d, file).centre_xyz(x.at_max[0], x.at_max[1], x.at_max[2]);
        o << ", centre (" << num(c[0]) << ", " << num(c[1]) << ", " << num(c[2]) << ") cm";
      }
      o << "\n  integral " << num(d.integral())
        << " (value x bin volume, GeV per primary for "
           "energy)\n";
      if (!d.errors.empty())
        o << "  relative errors from " << num(x.err_min) << " to " << num(x.err_max)
          << "; at the maximum " << num(x.err_at_max_value) << "\n";
    }
    if (!at.empty())
      o << "\nat (" << num(p[0]) << ", " << num(p[1]) << ", " << num(p[2]) << ") cm"
        << (probe.inside ? "" : " (outside the binning)") << ": binned " << num(probe.binned)
        << ", trilinear " << num(probe.trilinear) << "\n";
  }
  std::fputs(o.str().c_str(), stdout);
  return exit_ok;
}

}  // namespace

int cmd_inspect(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    print_usage();
    return exit_ok;
  }
  return guarded([&]() -> int {
    if (argc < 2) throw InputError("inspect needs a kind of file: armando inspect fluka FILE");
    const std::string kind = argv[1];
    if (kind != "fluka") throw InputError("inspect: unknown kind '" + kind + "'; known: fluka");
    std::string file, detector, at;
    bool json = false;
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw InputError(a + " needs a value");
        return argv[++i];
      };
      if (a == "--detector")
        detector = value();
      else if (a == "--at")
        at = value();
      else if (a == "--json")
        json = true;
      else if (!a.empty() && a[0] == '-')
        throw InputError("inspect fluka: unknown option '" + a +
                         "'; known: --detector, --at, --json");
      else if (file.empty())
        file = a;
      else
        throw InputError("inspect fluka takes one file, got '" + file + "' and '" + a + "'");
    }
    if (file.empty()) throw InputError("inspect fluka needs a FILE");
    return inspect_fluka(file, detector, at, json);
  });
}

}  // namespace armando::app
