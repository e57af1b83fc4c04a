// checkpoint.bin: what `boilcht run --restart OUT_DIR` continues from. Binary, this machine's byte
// order: a magic line, the format version, the payload and an FNV-1a 64 checksum of all before it.
// Written atomically (temporary name, then renamed).
#pragma once

#include <boilcht/fluid/fluid.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace boilcht::output {

constexpr std::uint32_t checkpoint_version = 3;

struct RunCheckpoint {
  std::uint64_t scene_fingerprint = 0;  // FNV-1a of the resolved scene: a restart runs the same scene
  std::uint64_t frames_written = 0;     // frames (and rows) on disk, all before time_s
  double time_s = 0.0;
  std::int64_t windows = 0;
  std::int64_t heater_steps = 0;        // CVODE steps before the checkpoint (the cumulative column)
  bool has_heater = false;
  std::vector<double> heater_state;     // HeaterCheckpoint::state
  std::vector<double> heater_top_flux_W_m2;
  // The fluid through its public checkpoint: every ParticleSet array (their count and element
  // sizes are checked on reading), time, wall heat and last step; no pressure-solver state (a
  // restored solver builds its AMG hierarchy afresh).
  bool has_fluid = false;
  fluid::FluidCheckpoint fluid;
  std::vector<double> run_totals;       // the run's own audit: heats, coupling counts, summary.json's maxima
};

std::uint64_t fnv1a(const std::string& bytes);

void write_checkpoint(const std::filesystem::path& file, const RunCheckpoint& checkpoint);
// Throws std::invalid_argument saying why (missing, another version, corrupt, another scene).
RunCheckpoint read_checkpoint(const std::filesystem::path& file, std::uint64_t scene_fingerprint);

}  // namespace boilcht::output
