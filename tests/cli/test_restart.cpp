// Checkpoint and restart (issue 27: heater-only, fluid-only and coupled scenes): a run killed at any time
// and continued with --restart ends with the same timeseries.csv, .pvd and frames as the
// uninterrupted run, byte for byte; a checkpoint of another version, a corrupt one or another
// scene's is refused.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <functional>
#include <random>
#include <thread>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_harness.hpp"
#include "timeseries_reader.hpp"

namespace {

using boilcht::testing::CommandResult;
using boilcht::testing::run_boilcht;
using boilcht::testing::scratch_dir;
namespace fs = std::filesystem;

std::string read_bytes(const fs::path& file) { return boilcht::testing::read_text(file); }

// 201 frames of a 256-cell heater, a checkpoint every 2 ms (20 frames): about a second.
const std::vector<std::string> ramp = {std::string(CASES_DIR) + "/heater_exponential_ramp.toml", "--quiet",
                                       "--set", "run.output_interval_s=1e-4", "--set", "heater.cells_x=32",
                                       "--set", "run.checkpoint_interval_s=2e-3"};

std::string quoted(const std::vector<std::string>& arguments) {
  std::string s;
  for (const auto& a : arguments) s += " '" + a + "'";
  return s;
}

pid_t spawn(std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), "run");
  return boilcht::testing::spawn_boilcht(arguments);
}

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

// Every output of `a` equals `b`'s byte for byte (run.log, with its wall times, aside).
void expect_same_outputs(const fs::path& a, const fs::path& b, const std::string& module = "heater",
                         long frames_expected = 201) {
  EXPECT_EQ(read_bytes(a / "timeseries.csv"), read_bytes(b / "timeseries.csv"));
  EXPECT_EQ(read_bytes(a / (module + ".pvd")), read_bytes(b / (module + ".pvd")));
  long frames = 0, differing = 0;
  for (const auto& f : fs::directory_iterator(a / module)) {
    ++frames;
    if (read_bytes(f.path()) != read_bytes(b / module / f.path().filename())) ++differing;
  }
  EXPECT_EQ(differing, 0) << "frames differ";
  EXPECT_EQ(frames, frames_expected);
  EXPECT_EQ(std::distance(fs::directory_iterator(b / module), fs::directory_iterator{}), frames_expected);
}

// SIGKILL (every fifth a SIGTERM) at seeded random times, each run continued from the last
// checkpoint, until one ends by itself; returns the number of signals sent.
int kill_and_restart(const std::vector<std::string>& scene, const fs::path& out, unsigned seed, int min_ms,
                     int max_ms) {
  std::mt19937 rng(seed);
  pid_t pid = spawn(with(scene, {"--out", out.string()}));
  int kills = 0, terms = 0, status = 0;
  for (; kills + terms < 25; ) {
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(min_ms, max_ms)(rng)));
    const bool term = (kills + terms) % 5 == 4;
    ::kill(pid, term ? SIGTERM : SIGKILL);
    ::waitpid(pid, &status, 0);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) break;  // it ended before the signal
    // A SIGTERM before main() has installed its handler ends the process by the default action.
    EXPECT_TRUE(term ? (WIFEXITED(status) && WEXITSTATUS(status) == 143) ||
                           (WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM)
                     : WIFSIGNALED(status));
    ++(term ? terms : kills);
    const bool checkpointed = fs::exists(out / "checkpoint.bin");
    // Without a checkpoint the run starts again, over the outputs of the killed one.
    pid = spawn(with(scene, checkpointed ? std::vector<std::string>{"--restart", out.string()}
                                         : std::vector<std::string>{"--out", out.string(), "--overwrite"}));
  }
  if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  std::cout << kills << " SIGKILLs and " << terms << " SIGTERMs, each followed by a restart\n";
  return kills + terms;
}

TEST(Restart, KilledAnyTimeAndRestartedEqualsTheUninterruptedRun) {
  const fs::path dir = scratch_dir("restart_kill");
  const CommandResult whole = run_boilcht("run" + quoted(with(ramp, {"--out", (dir / "whole").string()})));
  ASSERT_EQ(whole.status, 0) << whole.output;
  EXPECT_GE(kill_and_restart(ramp, dir / "killed", 27, 20, 100), 3) << "the runs ended before enough kills";
  expect_same_outputs(dir / "whole", dir / "killed");
}

// The dam break (AMG hierarchy kept over 8 solves), the same in ALE motion (points inserted and
// merged), a static steam bubble (two phases, surface tension), and the conjugate contact
// (heater + fluid through the exchanger, explicit and implicit coupling, summary.json), and film
// boiling (phase change, vapour properties that follow T, summary.json from the rows).
struct FluidScene {
  std::string label, name, end_time_s, output_interval_s, checkpoint_interval_s;  // 51 frames, 12 checkpoints
  std::vector<std::string> more = {};
};

void PrintTo(const FluidScene& s, std::ostream* os) { *os << s.label; }

class FluidRestart : public ::testing::TestWithParam<FluidScene> {};

TEST_P(FluidRestart, KilledAnyTimeAndRestartedEqualsTheUninterruptedRun) {
  const FluidScene& p = GetParam();
  const std::string name = p.name;
  const fs::path dir = scratch_dir("restart_fluid_" + p.label);
  const std::vector<std::string> scene = with({std::string(CASES_DIR) + "/" + name + ".toml", "--quiet",
                                               "--set", "run.end_time_s=" + p.end_time_s,
                                               "--set", "run.output_interval_s=" + p.output_interval_s,
                                               "--set", "run.checkpoint_interval_s=" + p.checkpoint_interval_s},
                                              p.more);
  const CommandResult whole = run_boilcht("run" + quoted(with(scene, {"--out", (dir / "whole").string()})));
  ASSERT_EQ(whole.status, 0) << whole.output;
  EXPECT_GE(kill_and_restart(scene, dir / "killed", 1027, 100, 400), 3) << "the runs ended before enough kills";
  for (const std::string module : {"heater", "fluid"}) {
    if (fs::exists(dir / "whole" / module)) expect_same_outputs(dir / "whole", dir / "killed", module, 51);
  }
  EXPECT_EQ(fs::exists(dir / "whole" / "summary.json"), fs::exists(dir / "killed" / "summary.json"));
  if (fs::exists(dir / "whole" / "summary.json")) {
    EXPECT_EQ(read_bytes(dir / "whole" / "summary.json"), read_bytes(dir / "killed" / "summary.json"));
  }
}

INSTANTIATE_TEST_SUITE_P(Restart, FluidRestart,
                         ::testing::Values(FluidScene{"dam_break", "dam_break", "0.05", "1e-3", "4e-3"},
                                           FluidScene{"dam_break_ale", "dam_break_ale", "0.05", "1e-3", "4e-3"},
                                           FluidScene{"static_bubble", "static_bubble", "0.006", "1.2e-4", "4.8e-4"},
                                           FluidScene{"conjugate_explicit", "conjugate_contact", "0.01", "2e-4", "8e-4"},
                                           FluidScene{"conjugate_implicit", "conjugate_contact", "0.01", "2e-4", "8e-4",
                                                      {"--set", "coupling.scheme=serial-implicit"}},
                                           FluidScene{"film_boiling", "film_boiling_300K", "1e-3", "2e-5", "8e-5"}),
                         [](const ::testing::TestParamInfo<FluidScene>& p) { return p.param.label; });

// A nucleating pool ([fluid.nucleation], issue #24): saturated water in a closed box over a wall
// 10 K superheated, a seed bubble at the first step that grows by evaporation and splits vapour
// particles. Killed and restarted, it repeats the uninterrupted run's rows (the nucleation ledger
// and the sites' state included), frames and summary.json byte for byte.
TEST(Restart, NucleatingPoolKilledAndRestartedEqualsTheUninterruptedRun) {
  const fs::path dir = scratch_dir("restart_nucleating_pool");
  const fs::path file = dir / "nucleating_pool.toml";
  boilcht::testing::write_text(file, R"([run]
end_time_s = 1.0e-4
output_interval_s = 2.0e-6

[physics]
heater = false
fluid = "mps"

[fluid]
spacing_m = 5.0e-6
periodic_x = true
gravity_y_m_s2 = -9.80665

[fluid.domain]
x_min_m = 0.0
x_max_m = 3.0e-4
y_min_m = 0.0
y_max_m = 4.0e-4

[fluid.bottom]
bc = "temperature"
temperature_K = 383.124

[fluid.top]
bc = "adiabatic"

[[fluid.blocks]]              # no edges: the whole domain
temperature_K = 373.124

[fluid.liquid]
density_kg_m3 = 958.3674966784074
viscosity_Pa_s = 2.8165796231786026e-4
conductivity_W_mK = 0.6772008002788759
specific_heat_J_kgK = 4215.644106850009

[fluid.phase_change]
enabled = true

[fluid.nucleation]
enabled = true
criterion = "superheat"
superheat_K = 5.0
sites_x_m = [1.5e-4]
)");
  const std::vector<std::string> scene = {file.string(), "--quiet", "--set", "run.checkpoint_interval_s=8e-6"};
  const CommandResult whole = run_boilcht("run" + quoted(with(scene, {"--out", (dir / "whole").string()})));
  ASSERT_EQ(whole.status, 0) << whole.output;
  EXPECT_GE(kill_and_restart(scene, dir / "killed", 2024, 300, 1500), 3) << "the runs ended before enough kills";
  expect_same_outputs(dir / "whole", dir / "killed", "fluid", 51);
  EXPECT_EQ(read_bytes(dir / "whole" / "summary.json"), read_bytes(dir / "killed" / "summary.json"));
}

TEST(Restart, ARunMayBeContinuedPastItsEndTime) {
  const fs::path dir = scratch_dir("restart_extend");
  ASSERT_EQ(run_boilcht("run" + quoted(with(ramp, {"--out", (dir / "whole").string()}))).status, 0);
  const CommandResult part = run_boilcht("run" + quoted(with(ramp, {"--out", (dir / "part").string(), "--set",
                                                                    "run.end_time_s=0.0117"})));
  ASSERT_EQ(part.status, 0) << part.output;
  const CommandResult rest = run_boilcht("run" + quoted(with(ramp, {"--restart", (dir / "part").string()})));
  ASSERT_EQ(rest.status, 0) << rest.output;
  // The partial run's last frame (t = 0.0117) is past its last checkpoint (t = 0.010): redone.
  expect_same_outputs(dir / "whole", dir / "part");
  EXPECT_NE(read_bytes(dir / "part" / "run.log").find("restarted from"), std::string::npos);
}

// SIGTERM writes a checkpoint where it stops; the continued run restarts CVODE there, which the
// uninterrupted one did not: the same solution within the integrator's tolerance (rtol 1e-6).
TEST(Restart, StoppedBySigtermAndRestartedReachesTheSameSolution) {
  const fs::path dir = scratch_dir("restart_term");
  const std::vector<std::string> plain(ramp.begin(), ramp.end() - 2);  // no periodic checkpoints
  ASSERT_EQ(run_boilcht("run" + quoted(with(plain, {"--out", (dir / "whole").string()}))).status, 0);
  const fs::path out = dir / "stopped";
  const pid_t pid = spawn(with(plain, {"--out", out.string()}));
  // Once a few rows are out (the handlers are in place long before).
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (read_bytes(out / "timeseries.csv").size() < 2000 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 143) << "the run ended before the signal";
  ASSERT_TRUE(fs::exists(out / "checkpoint.bin"));
  const CommandResult rest = run_boilcht("run" + quoted(with(plain, {"--restart", out.string()})));
  ASSERT_EQ(rest.status, 0) << rest.output;
  const auto a = boilcht::testing::read_timeseries(dir / "whole" / "timeseries.csv");
  const auto b = boilcht::testing::read_timeseries(out / "timeseries.csv");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t r = 0; r < a.rows.size(); ++r) {
    const std::size_t t_max = 2;  // heater_T_max_K
    EXPECT_NEAR(b.rows[r][t_max], a.rows[r][t_max], 1e-5 * a.rows[r][t_max]) << "row " << r;
  }
}

class BadCheckpoint : public ::testing::TestWithParam<std::string> {};

TEST_P(BadCheckpoint, IsRefusedWithExitTwo) {
  const std::string kind = GetParam();
  const fs::path out = scratch_dir("bad_checkpoint_" + kind) / "out";
  ASSERT_EQ(run_boilcht("run" + quoted(with(ramp, {"--out", out.string()}))).status, 0);
  std::string bytes = read_bytes(out / "checkpoint.bin");
  std::vector<std::string> arguments = with(ramp, {"--restart", out.string()});
  std::string expected;
  if (kind == "version") {
    bytes[19] = static_cast<char>(bytes[19] + 1);  // the version follows the 19-byte magic line
    expected = "format version";
  } else if (kind == "corrupt") {
    bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);
    expected = "corrupt";
  } else if (kind == "truncated") {
    bytes.resize(bytes.size() - 9);
    expected = "corrupt";
  } else if (kind == "other_scene") {
    arguments.insert(arguments.end(), {"--set", "heater.power.period_s=6e-3"});
    expected = "another scene";
  } else {
    fs::remove(out / "checkpoint.bin");
    expected = "no checkpoint";
  }
  if (kind != "missing") {
    std::ofstream f(out / "checkpoint.bin", std::ios::binary | std::ios::trunc);
    f << bytes;
  }
  const std::string before = read_bytes(out / "timeseries.csv");
  const CommandResult r = run_boilcht("run" + quoted(arguments));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("checkpoint.bin"), std::string::npos) << r.output;
  EXPECT_EQ(read_bytes(out / "timeseries.csv"), before) << "the refused restart touched the outputs";
}

INSTANTIATE_TEST_SUITE_P(Restart, BadCheckpoint,
                         ::testing::Values("version", "corrupt", "truncated", "other_scene", "missing"));

// A heater-only checkpoint is no checkpoint of a coupled scene, nor a restart folder of another.
TEST(Restart, CheckpointOfAnotherSceneIsRefused) {
  const fs::path out = scratch_dir("restart_other") / "out";
  ASSERT_EQ(run_boilcht("run" + quoted(with(ramp, {"--out", out.string()}))).status, 0);
  const CommandResult r = run_boilcht(
      fmt::format("run '{}/conjugate_contact.toml' --quiet --restart '{}'", CASES_DIR, out.string()));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("another scene"), std::string::npos) << r.output;
  const CommandResult both = run_boilcht(
      fmt::format("run '{}/conjugate_contact.toml' --quiet --restart '{}' --out /tmp", CASES_DIR, out.string()));
  EXPECT_EQ(both.status, 2) << both.output;
  EXPECT_NE(both.output.find("a restart writes into the folder it continues"), std::string::npos) << both.output;
}

}  // namespace
