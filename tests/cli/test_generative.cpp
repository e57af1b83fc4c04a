// Generative test (issue 27): seeded random mutations of the shipped scenes — a key deleted,
// renamed, retyped or set to an extreme value, a table dropped or an array element repeated —
// must each exit 0 (ran), 2 (refused) or 3 (stopped as diverging) within its time limit; never 1
// (unexpected), 134 (abort) or 139 (segfault). Runs are cut to 2e-4 s and held to 0.5 GB and 2000
// steps (--max-memory-GB, --max-steps: beyond them a run is refused with exit 2, or stopped with
// exit 3 when its step collapses), so that 1000 cost a few minutes.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <random>

#include "cli_harness.hpp"

namespace {

using boilcht::testing::run_boilcht;
using boilcht::testing::scratch_dir;
namespace fs = std::filesystem;

constexpr int shards = 10;
constexpr int mutations_per_shard = 100;
constexpr int seconds_per_run = 60;

// Every key of a table (and of the tables in its arrays of tables), as (table, key) pairs.
void collect_keys(toml::table& table, std::vector<std::pair<toml::table*, std::string>>& out) {
  for (auto& [key, node] : table) {
    out.emplace_back(&table, std::string(key.str()));
    if (auto* t = node.as_table()) collect_keys(*t, out);
    if (auto* a = node.as_array(); a && a->is_array_of_tables()) {
      for (auto& element : *a) collect_keys(*element.as_table(), out);
    }
  }
}

// A value of another type, or an extreme of the same.
void replace_value(toml::table& table, const std::string& key, std::mt19937& rng) {
  const std::vector<std::function<void()>> values = {
      [&] { table.insert_or_assign(key, 0.0); },
      [&] { table.insert_or_assign(key, -0.0); },
      [&] { table.insert_or_assign(key, -1.0); },
      [&] { table.insert_or_assign(key, 1e300); },
      [&] { table.insert_or_assign(key, -1e300); },
      [&] { table.insert_or_assign(key, 1e-300); },
      [&] { table.insert_or_assign(key, 5e-324); },
      [&] { table.insert_or_assign(key, 1e-9); },
      [&] { table.insert_or_assign(key, 1e9); },
      [&] { table.insert_or_assign(key, std::numeric_limits<double>::infinity()); },
      [&] { table.insert_or_assign(key, -std::numeric_limits<double>::infinity()); },
      [&] { table.insert_or_assign(key, std::numeric_limits<double>::quiet_NaN()); },
      [&] { table.insert_or_assign(key, std::numeric_limits<int64_t>::max()); },
      [&] { table.insert_or_assign(key, std::numeric_limits<int64_t>::min()); },
      [&] { table.insert_or_assign(key, int64_t{0}); },
      [&] { table.insert_or_assign(key, int64_t{-7}); },
      [&] { table.insert_or_assign(key, int64_t{3}); },
      [&] { table.insert_or_assign(key, true); },
      [&] { table.insert_or_assign(key, ""); },
      [&] { table.insert_or_assign(key, "none"); },
      [&] { table.insert_or_assign(key, std::string(100000, 'x')); },
      [&] { table.insert_or_assign(key, toml::array{1.0, 2.0}); },
      [&] { table.insert_or_assign(key, toml::table{}); },
      [&] { table.insert_or_assign(key, toml::table{{"x_min_m", 0.0}}); },
  };
  values[std::uniform_int_distribution<std::size_t>(0, values.size() - 1)(rng)]();
}

std::string renamed(std::string key, std::mt19937& rng) {
  std::uniform_int_distribution<std::size_t> at(0, key.size() - 1);
  switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
    case 0: key.erase(at(rng), 1); break;
    case 1: key.insert(at(rng), 1, 'e'); break;
    case 2: if (key.size() > 1) { const auto i = at(rng) % (key.size() - 1); std::swap(key[i], key[i + 1]); } break;
    default: key[at(rng)] = 'X'; break;
  }
  return key.empty() ? "k" : key;
}

// One mutation; returns what it did, for the failure message.
std::string mutate(toml::table& scene, std::mt19937& rng) {
  std::vector<std::pair<toml::table*, std::string>> keys;
  collect_keys(scene, keys);
  auto& [table, key] = keys[std::uniform_int_distribution<std::size_t>(0, keys.size() - 1)(rng)];
  toml::node* node = table->get(key);
  switch (std::uniform_int_distribution<int>(0, 5)(rng)) {
    case 0:
      table->erase(key);
      return "deleted " + key;
    case 1: {
      const std::string to = renamed(key, rng);
      node->visit([&](auto&& v) {
        std::decay_t<decltype(v)> copy = v;
        table->erase(key);
        table->insert_or_assign(to, std::move(copy));
      });
      return "renamed " + key + " to " + to;
    }
    case 2:
      if (auto* a = node->as_array(); a && !a->empty()) {
        (*a)[0].visit([&](auto&& v) {
          std::decay_t<decltype(v)> copy = v;
          a->push_back(std::move(copy));
        });
        return "repeated the first element of " + key;
      }
      [[fallthrough]];
    default:
      replace_value(*table, key, rng);
      return "set " + key + " to a new value";
  }
}

std::vector<std::string> shipped_scenes() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(CASES_DIR)) {
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class GenerativeMutations : public ::testing::TestWithParam<int> {};

TEST_P(GenerativeMutations, ExitZeroTwoOrThreeWithinTheTimeLimit) {
  const int shard = GetParam();
  const std::vector<std::string> scenes = shipped_scenes();
  ASSERT_GE(scenes.size(), 10u);
  const fs::path dir = scratch_dir(fmt::format("generative{}", shard));
  for (const char* table : {"heater_pulse.csv", "rapid_transient_nucleate_power.csv", "bubble_growth_superheated_profile.csv"})
    fs::copy_file(fs::path(CASES_DIR) / table, dir / table);
  std::map<int, int> statuses;
  for (int m = 0; m < mutations_per_shard; ++m) {
    const unsigned seed = static_cast<unsigned>(shard * mutations_per_shard + m);
    std::mt19937 rng(seed);
    const std::string name = scenes[std::uniform_int_distribution<std::size_t>(0, scenes.size() - 1)(rng)];
    toml::table scene = toml::parse_file((fs::path(CASES_DIR) / (name + ".toml")).string());
    scene["run"].as_table()->insert_or_assign("end_time_s", 2e-4);
    scene["run"].as_table()->insert_or_assign("output_interval_s", 1e-4);
    std::string what = mutate(scene, rng);
    if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) what += "; " + mutate(scene, rng);
    const fs::path file = dir / fmt::format("mutation{}.toml", seed);
    {
      std::ofstream out(file);
      out << scene << "\n";
    }
    const auto r = run_boilcht(fmt::format("run '{}' --quiet --out '{}' --max-memory-GB 0.5 --max-steps 2000",
                                           file.string(), (dir / "out").string()),
                               seconds_per_run);
    ++statuses[r.status];
    EXPECT_TRUE(r.status == 0 || r.status == 2 || r.status == 3)
        << "seed " << seed << " (" << name << ": " << what << "): exit " << r.status << "\n"
        << r.output.substr(0, 2000);
    if (r.status == 0 || r.status == 2 || r.status == 3) fs::remove(file);
    fs::remove_all(dir / "out");
  }
  for (const auto& [status, count] : statuses) std::cout << "exit " << status << ": " << count << "\n";
}

INSTANTIATE_TEST_SUITE_P(Shards, GenerativeMutations, ::testing::Range(0, shards));

}  // namespace
