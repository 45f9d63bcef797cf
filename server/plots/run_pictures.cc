#include "server/plots/run_pictures.h"

#include <exception>
#include <functional>

#include "server/results/atomic_file.h"

namespace slopesph::plots {
namespace {

// Draws through `draw` into `<png>.tmp`, then renames it into place: a failure leaves neither.
void draw_atomically(const std::filesystem::path& png,
                     const std::function<void(const std::filesystem::path&)>& draw) {
  const std::filesystem::path temporary = results::temporary_path(png);
  try {
    draw(temporary);
    results::commit_file(temporary, png);
  } catch (...) {
    results::remove_quietly(temporary);
    throw;
  }
}

}  // namespace

std::optional<ParticleField> particle_field_named(const std::string& name) {
  if (name == "plastic_strain") return ParticleField::plastic_strain;
  if (name == "displacement") return ParticleField::displacement;
  return std::nullopt;
}

std::vector<PictureFailure> write_run_pictures(const std::filesystem::path& result_h5,
                                               const std::filesystem::path& out_dir) noexcept {
  std::vector<PictureFailure> failures;
  const auto fail_all = [&](const std::string& reason) {
    for (const char* name : kRunPictureNames) failures.push_back({name, reason});
    return failures;
  };
  RunOverview run;
  ParticleFrame last;
  try {
    run = read_overview(result_h5);
    if (run.frame_times_s.empty()) return fail_all("result.h5 has no frames");
    last = read_frame(result_h5, run.frame_times_s.size() - 1);
  } catch (const std::exception& error) {
    return fail_all(error.what());
  }
  const std::function<void(const std::filesystem::path&)> drawers[] = {
      [&](const auto& png) { draw_particle_picture(run, last, ParticleField::plastic_strain, png); },
      [&](const auto& png) { draw_particle_picture(run, last, ParticleField::displacement, png); },
      [&](const auto& png) { draw_monitors_picture(run, png); },
      [&](const auto& png) { draw_energy_picture(run, png); },
  };
  for (std::size_t i = 0; i < std::size(kRunPictureNames); ++i) {
    try {
      draw_atomically(out_dir / kRunPictureNames[i], drawers[i]);
    } catch (const std::exception& error) {
      failures.push_back({kRunPictureNames[i], error.what()});
    }
  }
  return failures;
}

}  // namespace slopesph::plots
