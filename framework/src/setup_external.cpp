#include "setup_external.hpp"

#include "armando/error.hpp"

#if __has_include("armando/io/particle_file.hpp")
#include "armando/io/particle_file.hpp"
#define ARMANDO_HAVE_PARTICLE_FILE 1
#endif

namespace armando {

void load_external(const std::string& shape, const std::filesystem::path& path, const Params& r,
                   const Case& c, int material, double rho0, ParticleSet& ps) {
  (void)r, (void)c, (void)material, (void)rho0, (void)ps, (void)path;
  throw InputError("particles: shape '" + shape + "' is not available in this build");
}

}  // namespace armando
