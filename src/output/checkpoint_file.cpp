#include "checkpoint_file.hpp"

#include <fmt/format.h>

#include <cstring>
#include <type_traits>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "atomic_file.hpp"

namespace boilcht::output {

namespace {

constexpr char magic[] = "boilcht checkpoint\n";
constexpr std::size_t magic_size = sizeof(magic) - 1;

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

// Any vector of a trivially copyable type: its length, its element size and its bytes.
template <class T>
void put_vector(std::string& out, const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  put(out, static_cast<std::uint64_t>(v.size()));
  put(out, static_cast<std::uint32_t>(sizeof(T)));
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

std::uint32_t particle_arrays() {
  fluid::ParticleSet p;
  std::uint32_t n = 0;
  p.for_each_array([&n](auto&) { ++n; });
  return n;
}

// Reads forward through the payload; every read is bounds-checked.
class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    T value{};
    need(sizeof(T));
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  template <class T>
  void get_vector(std::vector<T>& v) {
    const auto n = get<std::uint64_t>();
    if (get<std::uint32_t>() != sizeof(T)) throw std::invalid_argument("the particle layout differs");
    if (n > (bytes_.size() - at_) / sizeof(T)) throw std::invalid_argument("truncated");
    v.resize(n);
    std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
  }
  std::size_t position() const { return at_; }

 private:
  void need(std::size_t n) const {
    if (bytes_.size() - at_ < n) throw std::invalid_argument("truncated");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

void write_checkpoint(const std::filesystem::path& file, const RunCheckpoint& c) {
  std::string out(magic, magic_size);
  put(out, checkpoint_version);
  put(out, c.scene_fingerprint);
  put(out, c.frames_written);
  put(out, c.time_s);
  put(out, c.windows);
  put(out, c.heater_steps);
  put(out, static_cast<std::uint8_t>(c.has_heater));
  put_vector(out, c.heater_state);
  put_vector(out, c.heater_top_flux_W_m2);
  put(out, static_cast<std::uint8_t>(c.has_fluid));
  if (c.has_fluid) {
    static_assert(std::is_trivially_copyable_v<fluid::StepStats>);
    put(out, particle_arrays());
    fluid::ParticleSet particles = c.fluid.particles;  // for_each_array visits a mutable set
    particles.for_each_array([&out](auto& array) { put_vector(out, array); });
    put(out, c.fluid.time_s);
    put_vector(out, c.fluid.wall_heat_J_m);
    put(out, c.fluid.last_step);
    static_assert(std::is_trivially_copyable_v<fluid::NucleationLedger>);
    put(out, c.fluid.nucleation);
  }
  put_vector(out, c.run_totals);
  put(out, fnv1a(out));
  write_file_atomically(file, out);
}

RunCheckpoint read_checkpoint(const std::filesystem::path& file, std::uint64_t scene_fingerprint) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw std::invalid_argument("no checkpoint file");
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const std::string bytes = s.str();
  if (bytes.size() < magic_size + sizeof(std::uint32_t) + sizeof(std::uint64_t) ||
      bytes.compare(0, magic_size, magic) != 0) {
    throw std::invalid_argument("not a boilcht checkpoint");
  }
  const std::string body = bytes.substr(0, bytes.size() - sizeof(std::uint64_t));
  std::uint32_t version = 0;
  std::memcpy(&version, bytes.data() + magic_size, sizeof(version));
  if (version != checkpoint_version) {
    throw std::invalid_argument(
        fmt::format("format version {}, this boilcht reads version {}", version, checkpoint_version));
  }
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body.size(), sizeof(stored));
  if (stored != fnv1a(body)) throw std::invalid_argument("corrupt (checksum mismatch)");
  const std::string payload = body.substr(magic_size + sizeof(std::uint32_t));
  Reader r(payload);
  RunCheckpoint c;
  try {
    c.scene_fingerprint = r.get<std::uint64_t>();
    c.frames_written = r.get<std::uint64_t>();
    c.time_s = r.get<double>();
    c.windows = r.get<std::int64_t>();
    c.heater_steps = r.get<std::int64_t>();
    c.has_heater = r.get<std::uint8_t>() != 0;
    r.get_vector(c.heater_state);
    r.get_vector(c.heater_top_flux_W_m2);
    c.has_fluid = r.get<std::uint8_t>() != 0;
    if (c.has_fluid) {
      if (r.get<std::uint32_t>() != particle_arrays()) throw std::invalid_argument("the particle layout differs");
      c.fluid.particles.for_each_array([&r](auto& array) { r.get_vector(array); });
      c.fluid.time_s = r.get<double>();
      r.get_vector(c.fluid.wall_heat_J_m);
      c.fluid.last_step = r.get<fluid::StepStats>();
      c.fluid.nucleation = r.get<fluid::NucleationLedger>();
    }
    r.get_vector(c.run_totals);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(e.what()) == "truncated" ? "corrupt (truncated)"
                                                                      : fmt::format("corrupt ({})", e.what()));
  }
  if (r.position() != payload.size()) throw std::invalid_argument("corrupt (trailing bytes)");
  if (c.scene_fingerprint != scene_fingerprint) {
    throw std::invalid_argument("written for another scene (the resolved scene differs: same file and --set "
                                "values are needed)");
  }
  return c;
}

}  // namespace boilcht::output
