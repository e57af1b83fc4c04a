// Inputs that used to crash, hang, allocate without bound or fail late (issue 27 items 1-8), and
// the stop on SIGINT / SIGTERM: each is refused with exit 2 before the run starts, or stops cleanly.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <functional>
#include <regex>
#include <thread>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_harness.hpp"

namespace {

using boilcht::testing::CommandResult;
using boilcht::testing::read_text;
using boilcht::testing::run_boilcht;
using boilcht::testing::scratch_dir;
using boilcht::testing::write_text;
namespace fs = std::filesystem;

std::string scene(const std::string& name) { return fmt::format("'{}/{}.toml'", CASES_DIR, name); }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// `check` and `run` both exit 2 with every fragment in the message, and the run creates no output.
void expect_refused(const std::string& name, const std::string& arguments, const std::vector<std::string>& fragments) {
  const fs::path out = scratch_dir("refused_" + name) / "out";
  for (const std::string verb : {"check", "run"}) {
    const auto start = std::chrono::steady_clock::now();
    const CommandResult r = run_boilcht(fmt::format("{} {}{}", verb, arguments,
                                                    verb == std::string("run") ? " --out '" + out.string() + "'" : ""));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, 2) << name << " " << verb << ": " << r.output;
    EXPECT_LT(seconds, 10.0) << name << " " << verb;
    for (const auto& f : fragments) {
      EXPECT_NE(r.output.find(f), std::string::npos) << name << " " << verb << ": lacks '" << f << "':\n" << r.output;
    }
  }
  EXPECT_FALSE(fs::exists(out)) << name << ": the run started";
}

// Item 1: the output interval's frame count overflowed a long (exit 139) or filled memory (hang).
TEST(Reliability, TinyOutputIntervalIsRefusedNamingTheFrameCount) {
  for (const std::string interval : {"1e-300", "1e-19", "1e-9"}) {
    expect_refused("interval" + interval, scene("heater_exponential_ramp") + " --set run.output_interval_s=" + interval,
                   {"run.output_interval_s", "output frames", "limit"});
  }
}

// Item 2: 6.5e7 particles were accepted by check and died in std::bad_alloc after 30 s.
TEST(Reliability, ParticleCountBeyondMemoryIsRefusedBeforeAllocation) {
  expect_refused("spacing", scene("dam_break") + " --set fluid.spacing_m=1e-5",
                 {"fluid.spacing_m", "particles", "GB", "--max-memory-GB"});
  // The limit is the user's: the shipped scene fits the default, not 10 MB.
  expect_refused("limit", scene("dam_break") + " --max-memory-GB 0.01", {"fluid.spacing_m", "0.01 GB"});
  const CommandResult r = run_boilcht("check " + scene("dam_break") + " --max-memory-GB 1");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("peak memory: about"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("particles: at most about"), std::string::npos) << r.output;
  // 3e6 heater cells: about 3.6 GB (3.36 GB measured at its peak, cases/README.md).
  expect_refused("heater_cells", scene("heater_step_power") + " --set heater.cells_x=100000 --max-memory-GB 2",
                 {"heater.layers[].cells, heater.cells_x", "heater cells", "GB"});
}

// The estimate `check` prints bounds the peak memory a run measures (getrusage of the child).
TEST(Reliability, PeakMemoryEstimateBoundsTheMeasuredPeak) {
  const std::string set = " --set fluid.spacing_m=7.14375e-4";  // a / 80: 15.7k particles
  const CommandResult c = run_boilcht("check " + scene("dam_break") + set);
  ASSERT_EQ(c.status, 0) << c.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(c.output, m, std::regex("peak memory: about ([0-9.e+-]+) GB"))) << c.output;
  const double estimate_kB = std::stod(m[1]) * 1e9 / 1024.0;
  const fs::path out = scratch_dir("peak_memory") / "out";
  const CommandResult r = run_boilcht("run " + scene("dam_break") + set + " --quiet --out '" + out.string() +
                                      "' --set run.end_time_s=2e-4 --set run.output_interval_s=1e-4");
  ASSERT_EQ(r.status, 0) << r.output;
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  const double measured_kB = static_cast<double>(usage.ru_maxrss);
  EXPECT_LE(measured_kB, estimate_kB) << "measured " << measured_kB << " kB";
  EXPECT_GE(measured_kB, 0.5 * estimate_kB) << "measured " << measured_kB << " kB: the estimate is too loose";
}

// A scene whose time step is so small that the run would never end: refused by check and run when
// time_step.max_s says so, by run alone when the capillary limit does (it needs the particles),
// and stopped with exit 3 when the step collapses during the run.
TEST(Reliability, RunsThatWouldNeverEndAreRefused) {
  expect_refused("max_s", scene("dam_break") + " --set fluid.time_step.max_s=1e-300",
                 {"fluid.time_step.max_s", "steps", "--max-steps"});
  expect_refused("heater_max_step", scene("heater_step_power") + " --set heater.solver.max_step_s=1e-300",
                 {"heater.solver.max_step_s", "--max-steps"});
  const fs::path out = scratch_dir("capillary") / "out";
  const CommandResult r = run_boilcht("run " + scene("static_bubble") + " --quiet --max-steps 1000 --out '" + out.string() +
                                      "' --set fluid.surface_tension_N_m=1e12");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("capillary"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  // The falling column's CFL step drops below end_time_s / 100 (1.6 ms) within 0.02 s: exit 3,
  // the frames before kept.
  const fs::path fall = scratch_dir("collapse") / "out";
  const CommandResult c =
      run_boilcht("run " + scene("dam_break") + " --quiet --max-steps 100 --out '" + fall.string() + "'");
  EXPECT_EQ(c.status, 3) << c.output;
  EXPECT_NE(c.output.find("fluid: the fluid's stable time step fell to"), std::string::npos) << c.output;
  EXPECT_TRUE(fs::exists(fall / "fluid" / "fluid_000001.vtp"));
}

// Item 3: blocks that hold no particle ran to exit 0 with "0 fluid".
TEST(Reliability, BlocksHoldingNoParticleAreRefused) {
  // Spacing larger than the block: check and run say so on the block's key.
  expect_refused("wide_spacing", scene("dam_break") + " --set fluid.spacing_m=0.12",
                 {"fluid.blocks[0].x_max_m", "holds no particle"});
  expect_refused("tiny_circle", scene("static_bubble") + " --set 'fluid.blocks[0].radius_m=1e-9'",
                 {"fluid.blocks[0].radius_m", "holds no particle"});
  // A vapour disc listed first covers the only liquid block: found when the particles are placed.
  const fs::path out = scratch_dir("covered") / "out";
  const CommandResult r = run_boilcht("run " + scene("static_bubble") + " --set 'fluid.blocks[0].radius_m=5e-3' --out '" +
                                      out.string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("fluid.blocks[1]: the block holds no particle"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

// Item 4: an index beyond a long was an uncaught std::out_of_range ("boilcht: stol", exit 1).
TEST(Reliability, HugeArrayIndexInSetIsRefused) {
  expect_refused("index", scene("dam_break") + " --set 'fluid.blocks[99999999999999999999].x_min_m=0.0'",
                 {"--set fluid.blocks[99999999999999999999].x_min_m", "no table"});
}

// Item 5: a folder named timeseries.csv failed the run after set-up with exit 1 and no reason.
TEST(Reliability, OutputFileBlockedByAFolderIsRefusedBeforeTheRun) {
  const fs::path out = scratch_dir("blocked") / "out";
  fs::create_directories(out / "timeseries.csv");
  const CommandResult r = run_boilcht("run " + scene("heater_step_power") + " --quiet --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((out / "timeseries.csv").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("taken by a folder"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "scene.resolved.toml")) << "the run started";
}

// Item 6: a missing key next to a valid near-spelled one was reported as an unknown key, and a
// block outside the domain was always blamed on x_min_m.
TEST(Reliability, MissingKeyIsNamedAndNotTakenForItsSibling) {
  const std::string dam = read_text(fs::path(CASES_DIR) / "dam_break.toml");
  const fs::path dir = scratch_dir("missing_key");
  for (const std::string key : {"x_min_m", "x_max_m", "y_min_m", "y_max_m"}) {
    // The block's own line of this key (the domain's comes first).
    const auto block = dam.find("[[fluid.blocks]]");
    const auto at = dam.find(key + " = ", block);
    ASSERT_NE(at, std::string::npos);
    std::string text = dam;
    text.erase(at, text.find('\n', at) - at + 1);
    write_text(dir / (key + ".toml"), text);
    const CommandResult r = run_boilcht(fmt::format("check '{}'", (dir / (key + ".toml")).string()));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("fluid.blocks[0]." + key + ": required key is missing"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("unknown key"), std::string::npos) << r.output;
  }
  // A real typo of a required key is still pointed at, on its line.
  write_text(dir / "typo.toml", replaced(dam, "y_max_m = 0.1143", "y_mx_m = 0.1143"));
  const CommandResult r = run_boilcht(fmt::format("check '{}'", (dir / "typo.toml").string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("fluid.blocks[0].y_mx_m: unknown key; did you mean y_max_m?"), std::string::npos) << r.output;
}

TEST(Reliability, BlockOutsideTheDomainIsBlamedOnTheEdgeThatIsOut) {
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"x_min_m", "-0.1"}, {"x_max_m", "0.5"}, {"y_min_m", "-0.1"}, {"y_max_m", "0.5"}}) {
    expect_refused("outside_" + key, scene("dam_break") + " --set 'fluid.blocks[0]." + key + "=" + value + "'",
                   {"fluid.blocks[0]." + key + ": the block must lie inside [fluid.domain]"});
  }
}

// Item 8: a folder or a device as the scene was "not found"; a 10 MB value was echoed whole; 200
// periods exactly read as "200 > 200"; a fluid failure said "fluid: fluid:".
TEST(Reliability, FolderOrDeviceAsTheSceneIsNamedForWhatItIs) {
  for (const auto& [path, reason] : std::vector<std::pair<std::string, std::string>>{
           {CASES_DIR, "is a directory"}, {"/dev/null", "not a regular file"}, {"/dev/zero", "not a regular file"}}) {
    const CommandResult r = run_boilcht(fmt::format("check '{}'", path));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(reason), std::string::npos) << r.output;
  }
}

TEST(Reliability, HugeValuesAreShortenedInMessages) {
  const std::string ramp = read_text(fs::path(CASES_DIR) / "heater_exponential_ramp.toml");
  const fs::path dir = scratch_dir("huge_value");
  const std::string huge(10'000'000, 'a');
  write_text(dir / "value.toml", replaced(ramp, "shape = \"exponential\"", "shape = \"" + huge + "\""));
  write_text(dir / "key.toml", replaced(ramp, "[heater]\n", "[heater]\n" + huge + " = 1\n"));
  for (const std::string file : {"value.toml", "key.toml"}) {
    const auto start = std::chrono::steady_clock::now();
    const CommandResult r = run_boilcht(fmt::format("check '{}'", (dir / file).string()));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, 2) << file;
    EXPECT_LT(r.output.size(), 1000u) << file;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("\\.\\.\\. \\(1000000[0-9] characters\\)"))) << r.output;
    EXPECT_LT(seconds, 10.0) << file;
  }
}

// 0.057 / 0.000285 is 200 in decimal but 200 + 1 ulp in binary (it was refused as "200 > 200").
TEST(Reliability, TwoHundredPeriodsExactlyIsTheLimitItself) {
  const std::string ramp = scene("heater_exponential_ramp") + " --set run.end_time_s=0.057";
  const CommandResult r = run_boilcht("check " + ramp + " --set heater.power.period_s=0.000285");
  EXPECT_EQ(r.status, 0) << r.output;
  expect_refused("periods", ramp + " --set heater.power.period_s=0.000284", {"heater.power.period_s", "200.704225 > 200"});
}

TEST(Reliability, FluidFailureNamesTheFluidOnce) {
  const fs::path out = scratch_dir("fluid_failure") / "out";
  const CommandResult r = run_boilcht("run " + scene("dam_break") + " --quiet --out '" + out.string() +
                                      "' --set 'fluid.blocks[0].velocity_x_m_s=1e4' --set run.end_time_s=0.01 "
                                      "--set run.output_interval_s=0.005");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("run failed: fluid: "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("fluid: fluid:"), std::string::npos) << r.output;
}

// ---------------------------------------------------------------------------------------------
// Signals (item 7): boilcht started as a child that the test can signal.

struct Child {
  pid_t pid = -1;
  int wait_status = 0;
};

Child spawn(const std::vector<std::string>& arguments) { return Child{boilcht::testing::spawn_boilcht(arguments), 0}; }

bool wait_for(const std::function<bool()>& ready, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

std::size_t rows_of(const fs::path& csv) {
  const std::string text = read_text(csv);
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  return lines > 0 ? lines - 1 : 0;
}

// Frames listed in a .pvd, each checked to exist on disk.
std::size_t frames_of(const fs::path& pvd) {
  const std::string text = read_text(pvd);
  const std::regex entry("file=\"([^\"]+)\"");
  std::size_t n = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it, ++n) {
    EXPECT_TRUE(fs::exists(pvd.parent_path() / (*it)[1].str())) << (*it)[1];
  }
  return n;
}

std::vector<std::string> long_coupled_run(const fs::path& out) {
  return {"run", std::string(CASES_DIR) + "/conjugate_contact.toml", "--quiet", "--out", out.string(),
          "--set", "run.end_time_s=1.0"};
}

class StopSignals : public ::testing::TestWithParam<int> {};

TEST_P(StopSignals, FinishTheStepWriteLogAndSummaryAndExit128PlusSignal) {
  const int signal = GetParam();
  const fs::path out = scratch_dir(fmt::format("signal{}", signal)) / "out";
  Child c = spawn(long_coupled_run(out));
  ASSERT_TRUE(wait_for([&] { return rows_of(out / "timeseries.csv") >= 2; }, 60.0)) << "no second row";
  ::kill(c.pid, signal);
  const auto sent = std::chrono::steady_clock::now();
  ::waitpid(c.pid, &c.wait_status, 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  ASSERT_TRUE(WIFEXITED(c.wait_status));
  EXPECT_EQ(WEXITSTATUS(c.wait_status), 128 + signal);
  EXPECT_LT(seconds, 5.0);
  const std::string log = read_text(out / "run.log");
  EXPECT_TRUE(std::regex_search(log, std::regex("stopped by signal [0-9]+ \\((SIGINT|SIGTERM)\\) at t = [0-9.e-]+ s")))
      << log;
  EXPECT_NE(log.find("wall time"), std::string::npos) << log;
  EXPECT_NE(read_text(out / "summary.json").find("\"end_time_s\""), std::string::npos);
  // Every frame due is written with its row: one row per frame.
  EXPECT_EQ(rows_of(out / "timeseries.csv"), frames_of(out / "fluid.pvd"));
  EXPECT_EQ(rows_of(out / "timeseries.csv"), frames_of(out / "heater.pvd"));
}

INSTANTIATE_TEST_SUITE_P(Reliability, StopSignals, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& p) { return p.param == SIGINT ? "SIGINT" : "SIGTERM"; });

// Whether `signal` is pending for the process (not yet taken by its handler): /proc ShdPnd.
bool signal_pending(pid_t pid, int signal) {
  std::ifstream in(fmt::format("/proc/{}/status", pid));
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("ShdPnd:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (signal - 1)) & 1u;
  }
  return false;
}

TEST(Reliability, SecondSignalStopsAtOnceLeavingOutputsValid) {
  // 57k particles: a step takes long enough for the second signal to land inside it.
  const fs::path out = scratch_dir("second_signal") / "out";
  Child c = spawn({"run", std::string(CASES_DIR) + "/dam_break.toml", "--quiet", "--out", out.string(),
                           "--set", "fluid.spacing_m=3.571875e-4"});
  ASSERT_TRUE(wait_for([&] { return rows_of(out / "timeseries.csv") >= 1; }, 60.0));
  ::kill(c.pid, SIGTERM);
  // Two pending SIGTERMs are one: send the second once the handler has taken the first.
  ASSERT_TRUE(wait_for([&] { return !signal_pending(c.pid, SIGTERM); }, 5.0));
  ::kill(c.pid, SIGTERM);
  const auto sent = std::chrono::steady_clock::now();
  ::waitpid(c.pid, &c.wait_status, 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  ASSERT_TRUE(WIFSIGNALED(c.wait_status)) << "exit status " << WEXITSTATUS(c.wait_status);
  EXPECT_EQ(WTERMSIG(c.wait_status), SIGTERM);
  EXPECT_LT(seconds, 0.5);
  EXPECT_LE(rows_of(out / "timeseries.csv"), frames_of(out / "fluid.pvd"));
}

// After a SIGKILL at any time the rows never outnumber the frames (frames are written first).
TEST(Reliability, AfterAKillRowsNeverOutnumberFrames) {
  for (int k = 0; k < 6; ++k) {
    const fs::path out = scratch_dir(fmt::format("kill{}", k)) / "out";
    Child c = spawn(long_coupled_run(out));
    ASSERT_TRUE(wait_for([&] { return rows_of(out / "timeseries.csv") >= 1; }, 60.0));
    std::this_thread::sleep_for(std::chrono::milliseconds(37 * k));
    ::kill(c.pid, SIGKILL);
    ::waitpid(c.pid, &c.wait_status, 0);
    EXPECT_LE(rows_of(out / "timeseries.csv"), frames_of(out / "fluid.pvd")) << k;
    EXPECT_LE(rows_of(out / "timeseries.csv"), frames_of(out / "heater.pvd")) << k;
    EXPECT_NE(read_text(out / "run.log").find("command: "), std::string::npos) << k;
  }
}

}  // namespace
